// expect: reject 4
// WebGL 2 code without `#version 300 es` on its first line is WebGL 1 code: no in/out.
precision highp float;
in vec4 a_position;
void main() {
    gl_Position = a_position;
}
