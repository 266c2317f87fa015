// GLSL.std.450 determinant() and inverse() for 2x2, 3x3 and 4x4 matrices, per lane by
// cofactor expansion (inverse = adjugate / determinant).
#include <spirv/unified1/GLSL.std.450.h>

#include "interpreter/lane_ops.hpp"

namespace pipette::interp {

namespace {

// Loads lane l of an n x n column-major matrix into m[column][row].
inline void loadMatrix(const float* src, uint32_t n, uint32_t l, float m[4][4]) {
  for (uint32_t c = 0; c < n; ++c)
    for (uint32_t r = 0; r < n; ++r) m[c][r] = src[(c * n + r) * kLanes + l];
}

inline float det2(float a, float b, float c, float d) { return a * d - b * c; }

float det3(const float m[4][4]) {
  return m[0][0] * det2(m[1][1], m[2][1], m[1][2], m[2][2]) -
         m[1][0] * det2(m[0][1], m[2][1], m[0][2], m[2][2]) +
         m[2][0] * det2(m[0][1], m[1][1], m[0][2], m[1][2]);
}

// Minor of (column c, row r) of an n x n matrix.
float minor(const float m[4][4], uint32_t n, uint32_t c, uint32_t r) {
  float sub[4][4] = {};
  for (uint32_t i = 0, si = 0; i < n; ++i) {
    if (i == c) continue;
    for (uint32_t j = 0, sj = 0; j < n; ++j) {
      if (j == r) continue;
      sub[si][sj++] = m[i][j];
    }
    ++si;
  }
  if (n == 2) return sub[0][0];
  if (n == 3) return det2(sub[0][0], sub[1][0], sub[0][1], sub[1][1]);
  return det3(sub);
}

float determinant(const float m[4][4], uint32_t n) {
  if (n == 2) return det2(m[0][0], m[1][0], m[0][1], m[1][1]);
  if (n == 3) return det3(m);
  float sum = 0.0f;
  for (uint32_t c = 0; c < 4; ++c)
    sum += ((c & 1) ? -1.0f : 1.0f) * m[c][0] * minor(m, 4, c, 0);
  return sum;
}

void opDeterminant(ExecState& s, const Instruction& in) {
  const float* src = s.creg<float>(in.a);
  const uint32_t n = in.c;
  writeLanes<float>(s, in.result, 1, [=](uint32_t, uint32_t l) {
    float m[4][4];
    loadMatrix(src, n, l, m);
    return determinant(m, n);
  });
}

void opMatrixInverse(ExecState& s, const Instruction& in) {
  const float* src = s.creg<float>(in.a);
  const uint32_t n = in.c;
  float result[16][kLanes];
  for (uint32_t l = 0; l < kLanes; ++l) {
    float m[4][4];
    loadMatrix(src, n, l, m);
    float inv = 1.0f / determinant(m, n);
    // inverse[c][r] = cofactor(r, c) / det (the adjugate is the transposed cofactor matrix)
    for (uint32_t c = 0; c < n; ++c)
      for (uint32_t r = 0; r < n; ++r)
        result[c * n + r][l] = (((c + r) & 1) ? -1.0f : 1.0f) * minor(m, n, r, c) * inv;
  }
  writeLanes<float>(s, in.result, n * n, [&](uint32_t w, uint32_t l) { return result[w][l]; });
}

}  // namespace

bool isMatrixFunction(uint32_t instruction) {
  return instruction == GLSLstd450Determinant || instruction == GLSLstd450MatrixInverse;
}

void lowerMatrixFunction(Decoder& d, const RawInstruction& ri, uint32_t instruction) {
  Handler h = instruction == GLSLstd450Determinant ? opDeterminant : opMatrixInverse;
  Instruction& in = d.emit(ri, h, d.defineResult(ri.operand(1), ri.operand(2)));
  in.a = d.reg(ri.operand(5));
  in.c = d.type(d.typeOf(ri.operand(5))).count;
  in.n = d.type(ri.operand(1)).words;
}

}  // namespace pipette::interp
