// expect: reject 6
// Mesa offers GL_ARB_derivative_control's functions to fragment shaders only.
#version 150
#extension GL_ARB_derivative_control : enable
in vec4 p;
void main() { gl_Position = vec4(dFdxFine(p.x)); }
