// expect: reject 9
// The classic: no `;` after the declaration on line 9.
#version 330 core
out vec4 FragColor;
in vec3 ourColor;
void main()
{
    float brightness = 0.8;
    vec3 color = ourColor * brightness
    FragColor = vec4(color, 1.0);
}
