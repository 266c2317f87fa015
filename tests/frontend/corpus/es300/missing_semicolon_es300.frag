#version 300 es
// expect: reject 8
// A missing `;` at the end of line 8.
precision mediump float;
uniform vec4 u_color;
out vec4 outColor;
void main() {
    vec4 c = u_color * 0.5
    outColor = c;
}
