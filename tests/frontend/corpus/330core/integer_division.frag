// expect: accept
// warning: 10
// 1/2 is an integer division, 0, before it becomes a float: the ambient term vanishes.
#version 330 core
in vec3 Normal;
uniform vec3 lightDir;
out vec4 FragColor;
void main()
{
    float ambient = 1/2;
    float diffuse = max(dot(normalize(Normal), lightDir), 0.0);
    FragColor = vec4(vec3(ambient + diffuse), 1.0);
}
