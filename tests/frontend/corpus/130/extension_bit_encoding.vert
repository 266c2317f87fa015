// expect: accept
// GL_ARB_shader_bit_encoding under 1.30 (glslang 12 declares these from 1.50 only).
#version 130
#extension GL_ARB_shader_bit_encoding : enable
in vec4 p;
void main() { gl_Position = vec4(intBitsToFloat(floatBitsToInt(p.xy)), uintBitsToFloat(floatBitsToUint(p.zw))); }
