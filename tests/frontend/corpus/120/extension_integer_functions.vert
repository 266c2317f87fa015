// expect: accept
// Mesa takes GL_MESA_shader_integer_functions under 1.10 and 1.20 too (int forms; uint is 1.30's).
#version 120
#extension GL_MESA_shader_integer_functions : enable
uniform ivec2 i;
void main() { gl_Position = vec4(findMSB(i), 0.0, 1.0); }
