// expect: accept
// GL_ARB_shading_language_packing under 1.30: glslang 12 declares these from 1.50 only.
#version 130
#extension GL_ARB_shading_language_packing : enable
uniform vec2 v;
out vec4 c;
void main() { c = vec4(float(packHalf2x16(v)), unpackUnorm4x8(1u).xyz); }
