#version 300 es
// expect: accept
// ES 3.00: unsigned integers, bit operations and switch.
precision mediump float;
uniform uint u_bits;
out vec4 outColor;
void main() {
    uint low = u_bits & 0xFFu;
    switch (int(low % 3u)) {
    case 0: outColor = vec4(1.0, 0.0, 0.0, 1.0); break;
    case 1: outColor = vec4(0.0, 1.0, 0.0, 1.0); break;
    default: outColor = vec4(0.0, 0.0, 1.0, 1.0);
    }
}
