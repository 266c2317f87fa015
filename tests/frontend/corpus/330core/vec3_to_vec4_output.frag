// expect: reject 11
// The colour is a vec4: a vec3 result needs vec4(result, 1.0).
#version 330 core
out vec4 FragColor;
in vec3 Normal;
uniform vec3 lightDir;
void main()
{
    float diff = max(dot(normalize(Normal), lightDir), 0.0);
    vec3 result = vec3(diff);
    FragColor = result;
}
