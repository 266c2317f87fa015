// expect: reject 10
// The same local declared twice (a pasted line).
#version 330 core
in vec3 Normal;
out vec4 FragColor;
void main()
{
    vec3 color = normalize(Normal) * 0.5 + 0.5;
    color *= 0.8;
    vec3 color = vec3(1.0);
    FragColor = vec4(color, 1.0);
}
