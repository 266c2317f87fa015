// expect: reject 6
// packHalf2x16 is GLSL 4.20 core; without the #extension a 1.30 shader has no such function.
#version 130
uniform vec2 v;
out vec4 c;
void main() { c = vec4(float(packHalf2x16(v))); }
