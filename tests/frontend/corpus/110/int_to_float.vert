// expect: reject 7
// GLSL 1.10 has no implicit conversions (1.10 section 4.1.10): an int does not become a float.
#version 110
uniform int count;
void main()
{
    float f = count;
    gl_Position = ftransform() * f;
}
