// expect: reject 8
// There is no implicit conversion to uint from float (nor from int).
#version 130
uniform float level;
out vec4 color;
void main()
{
    uint bits = level;
    color = vec4(float(bits));
}
