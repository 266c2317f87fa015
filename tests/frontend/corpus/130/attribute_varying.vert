// expect: accept
// warning: 6
// warning: 7
// attribute and varying are deprecated from GLSL 1.30 on: compiled, with a warning.
#version 130
attribute vec4 position;
varying vec4 color;
void main()
{
    color = position * 0.5 + 0.5;
    gl_Position = position;
}
