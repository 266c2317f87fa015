// expect: reject 6
// Unsigned integers are GLSL 1.30.
#version 110
void main()
{
    uint id = 3u;
    gl_Position = ftransform();
}
