// expect: reject 6
// uaddCarry is GLSL 4.00 core (or an extension's): a plain 1.30 shader has no such function.
#version 130
uniform uvec4 x, y;
out vec4 c;
void main() { uvec4 carry; c = vec4(uaddCarry(x, y, carry)); }
