// expect: reject 7
// gl_FrontColor is compatibility-only; in the core profile declare an `out` of your own.
#version 150 core
in vec4 position;
void main()
{
    gl_FrontColor = vec4(1.0);
    gl_Position = position;
}
