// expect: reject 5
// One uniform, two types: GL refuses to link (and neither glUniform3f nor glUniform4f could set it).
#version 330 core
in vec3 color;
uniform vec4 tint;
out vec4 FragColor;
void main()
{
    FragColor = vec4(color, 1.0) * tint;
}
