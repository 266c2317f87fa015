#version 300 es
// expect: reject 12
// texture2D() is gone in GLSL ES 3.00: use texture().
// mesa-differs: Mesa 22.3 still takes texture2D() in GLSL ES 3.00; the GLSL ES 3.00 specification
// has no such function, and WebGL 2 (ANGLE) and glslang refuse it. Pipette refuses it, so that a
// WebGL 2 shader does not pass here and fail in the browser.
precision mediump float;
uniform sampler2D u_image;
in vec2 v_uv;
out vec4 outColor;
void main() {
    outColor = texture2D(u_image, v_uv);
}
