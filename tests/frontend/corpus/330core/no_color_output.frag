// expect: accept
// warning: 6
// FragColor is declared but never assigned: the colour is undefined.
#version 330 core
in vec3 Normal;
out vec4 FragColor;
void main()
{
    vec3 n = normalize(Normal);
    vec4 color = vec4(n * 0.5 + 0.5, 1.0);
}
