#version 300 es
// expect: reject 9
// texture2D() is gone in GLSL ES 3.00: use texture().
precision mediump float;
uniform sampler2D u_image;
in vec2 v_uv;
out vec4 outColor;
void main() {
    outColor = texture2D(u_image, v_uv);
}
