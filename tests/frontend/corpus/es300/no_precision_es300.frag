#version 300 es
// expect: reject 4
// A fragment shader still needs a default float precision in ES 3.00.
in vec2 v_uv;
out vec4 outColor;
void main() {
    outColor = vec4(v_uv, 0.0, 1.0);
}
