// expect: accept
// GL_MESA_shader_integer_functions under 1.30: ARB_gpu_shader5's integer functions (glslang 12
// knows no such extension; it has them as GLSL 4.00 core).
#version 130
#extension GL_MESA_shader_integer_functions : require
uniform uvec4 x, y;
uniform ivec2 i;
out vec4 c;
void main() {
  uvec4 carry, msb, lsb;
  uvec4 sum = uaddCarry(x, y, carry);
  umulExtended(x, y, msb, lsb);
  int e;
  float m = frexp(3.0, e);
  c = vec4(sum + carry + msb + lsb) + vec4(bitCount(x) + findMSB(i).xyxy + bitfieldExtract(i, 1, 2).xyxy) + m + float(e);
}
