// expect: accept
// GL_EXT_shader_integer_mix under 1.30: mix() choosing bools and uints by a bool.
#version 130
#extension GL_EXT_shader_integer_mix : enable
uniform bool a, b, s;
uniform uint x, y;
out vec4 c;
void main() { c = vec4(mix(a, b, s) ? 1.0 : 0.0, float(mix(x, y, s)), 0, 1); }
