#version 300 es
// expect: accept
// warning: 8
// vec3(1/3) compiles in GLSL ES too (a constructor converts), and is vec3(0).
precision mediump float;
out vec4 outColor;
void main() {
    vec3 third = vec3(1/3);
    outColor = vec4(third, 1.0);
}
