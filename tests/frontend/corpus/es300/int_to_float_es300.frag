#version 300 es
// expect: reject 8
// No implicit int -> float in any GLSL ES.
precision mediump float;
uniform int u_level;
out vec4 outColor;
void main() {
    float level = u_level;
    outColor = vec4(level);
}
