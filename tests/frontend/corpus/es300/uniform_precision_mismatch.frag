#version 300 es
// expect: reject 5
// A uniform in both stages must have the same precision in GLSL ES.
precision mediump float;
uniform float u_scale;
out vec4 outColor;
void main() {
    outColor = vec4(u_scale);
}
