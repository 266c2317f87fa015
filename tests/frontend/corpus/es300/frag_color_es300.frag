#version 300 es
// expect: reject 6
// gl_FragColor is gone in GLSL ES 3.00: declare `out vec4 outColor;`.
precision mediump float;
void main() {
    gl_FragColor = vec4(1.0);
}
