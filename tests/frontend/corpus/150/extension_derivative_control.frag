// expect: accept
// GL_ARB_derivative_control under 1.50 (glslang 12 declares it from 4.00 only).
#version 150
#extension GL_ARB_derivative_control : enable
in vec4 p;
out vec4 c;
void main() { c = vec4(dFdxFine(p.x), dFdyCoarse(p.xy), fwidthFine(p.w)); }
