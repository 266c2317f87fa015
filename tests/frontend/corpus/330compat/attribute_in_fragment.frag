// expect: reject 4
// `attribute` is for vertex shader inputs only.
#version 330 compatibility
attribute vec4 color;
void main()
{
    gl_FragColor = color;
}
