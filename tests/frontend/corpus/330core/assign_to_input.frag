// expect: reject 9
// Inputs are read-only: normalize into a local instead.
#version 330 core
in vec3 Normal;
uniform vec3 lightDir;
out vec4 FragColor;
void main()
{
    Normal = normalize(Normal);
    FragColor = vec4(vec3(max(dot(Normal, lightDir), 0.0)), 1.0);
}
