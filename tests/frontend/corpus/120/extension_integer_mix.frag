// expect: reject 6
// Mesa offers GL_EXT_shader_integer_mix's mix(bool, bool, bool) from GLSL 1.30 only.
#version 120
#extension GL_EXT_shader_integer_mix : enable
uniform bool a, b, s;
void main() { gl_FragColor = vec4(mix(a, b, s) ? 1.0 : 0.0); }
