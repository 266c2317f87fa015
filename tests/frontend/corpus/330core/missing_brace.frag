// expect: reject 10
// An `if` block whose closing brace went missing: the `else` comes inside the block.
#version 330 core
out vec4 FragColor;
uniform float t;
void main()
{
    if (t > 0.5) {
        FragColor = vec4(1.0);
    else
        FragColor = vec4(0.0);
}
