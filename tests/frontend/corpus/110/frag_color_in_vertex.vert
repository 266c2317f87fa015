// expect: reject 7
// gl_FragColor is a fragment shader output; a vertex shader cannot write it.
#version 110
void main()
{
    gl_Position = ftransform();
    gl_FragColor = gl_Color;
}
