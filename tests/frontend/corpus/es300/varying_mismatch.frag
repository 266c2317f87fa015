#version 300 es
// expect: reject 5
// v_uv is a vec2 in the vertex shader.
precision mediump float;
in vec3 v_uv;
out vec4 outColor;
void main() {
    outColor = vec4(v_uv, 1.0);
}
