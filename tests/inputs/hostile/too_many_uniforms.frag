#version 330 core
// 4100 vec4 uniforms: 16400 components, more than any desktop GPU takes (16384).
uniform vec4 uValues[4100];
out vec4 color;
void main() { color = uValues[int(gl_FragCoord.x)]; }
