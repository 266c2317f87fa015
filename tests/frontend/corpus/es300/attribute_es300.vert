#version 300 es
// expect: reject 4
// attribute and varying are reserved words in GLSL ES 3.00.
attribute vec4 a_position;
void main() {
    gl_Position = a_position;
}
