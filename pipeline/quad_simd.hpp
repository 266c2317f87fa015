// Vectors for the per-quad work around the interpreter (barycentrics, varyings, depth, colour
// conversion): four lanes, one 2x2 quad in a 128-bit vector, and the wide ones (f32xWide, two
// quads with AVX) for runs of quads of one triangle. GCC's vector extensions give SSE/AVX code
// without intrinsics and with the same arithmetic, lane for lane, as the scalar expressions
// they replace (the operations are element-wise IEEE).
#pragma once
#include <cstdint>
#include <cstring>

namespace pipette::pipeline {

using f32x4 = float __attribute__((vector_size(16)));
using i32x4 = int32_t __attribute__((vector_size(16)));
using u32x4 = uint32_t __attribute__((vector_size(16)));

inline f32x4 splat(float v) { return f32x4{v, v, v, v}; }

// Loads and stores go through memcpy: `p` may be float storage or a batch's register words
// (float bits in uint32_t), and memcpy reads either without breaking the aliasing rules.
inline f32x4 loadF32x4(const void* p) {
  f32x4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void storeF32x4(void* p, f32x4 v) { std::memcpy(p, &v, sizeof v); }

using u64x2 = uint64_t __attribute__((vector_size(16)));

// A quad's four 32-bit values in memory, two adjacent ones in each of two rows, as lanes
// 0 1 / 2 3, and back. Built from two 64-bit halves in registers: assembling them in a
// stack temporary would make the 16-byte load wait for the two 8-byte stores (a failed
// store-to-load forward costs more than the rest of the quad's depth test).
inline u32x4 loadQuadRows(const void* row0, const void* row1) {
  uint64_t a, b;
  std::memcpy(&a, row0, 8);
  std::memcpy(&b, row1, 8);
  return u32x4(u64x2{a, b});  // a vector cast is a bit cast
}
inline void storeQuadRows(void* row0, void* row1, u32x4 v) {
  const u64x2 halves = u64x2(v);
  const uint64_t a = halves[0], b = halves[1];
  std::memcpy(row0, &a, 8);
  std::memcpy(row1, &b, 8);
}

// Lane offsets of a quad's pixels from its origin: lane 0 (0,0), 1 (1,0), 2 (0,1), 3 (1,1).
inline constexpr f32x4 kQuadLaneOffsetX = {0.0f, 1.0f, 0.0f, 1.0f};
inline constexpr f32x4 kQuadLaneOffsetY = {0.0f, 0.0f, 1.0f, 1.0f};

// Bit l of the result is set when lane l of the comparison result `m` is true (all ones).
inline uint32_t laneBits(i32x4 m) {
#if defined(__SSE__)
  return uint32_t(__builtin_ia32_movmskps(f32x4(m)));  // the sign bits, one instruction (a bit cast)
#else
  return (uint32_t(m[0]) & 1u) | (uint32_t(m[1]) & 2u) | (uint32_t(m[2]) & 4u) | (uint32_t(m[3]) & 8u);
#endif
}

// Vectors for work on a whole batch of lanes: the widest the target handles natively (eight
// lanes with AVX; GCC splits wider generic vectors badly, a select becoming per-lane branches),
// used a chunk at a time.
#if defined(__AVX__)
using f32xWide = float __attribute__((vector_size(32)));
using i32xWide = int32_t __attribute__((vector_size(32)));
using u32xWide = uint32_t __attribute__((vector_size(32)));
#else
using f32xWide = f32x4;
using i32xWide = i32x4;
using u32xWide = u32x4;
#endif

template <class V>
constexpr uint32_t laneCount = uint32_t(sizeof(V) / sizeof(float));

// The same operations on either width. splatAs: every lane v; x - (+0) is x for every x,
// -0.0 included (which `V{} + v` would make +0.0), so the subtraction folds away.
template <class V>
[[gnu::always_inline]] inline V splatAs(float v) {
  return v - V{};
}
template <class V>
[[gnu::always_inline]] inline V loadAs(const void* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V>
[[gnu::always_inline]] inline void storeAs(void* p, V v) {
  std::memcpy(p, &v, sizeof v);
}

// toUnorm8 (framebuffer.hpp) on every lane of V, as the integer vector I of its width: 0 for
// NaN and v <= 0, 255 for v >= 1, else trunc(v * 255 + 0.5). Clamping first gives the same
// bytes: 1 * 255 + 0.5 truncates to 255.
template <class V, class I>
[[gnu::always_inline]] inline I toUnorm8Lanes(V v) {
  const V zero = splatAs<V>(0.0f), one = splatAs<V>(1.0f);
  V c = v > zero ? v : zero;  // NaN compares false: 0
  c = c < one ? c : one;
  return __builtin_convertvector(c * splatAs<V>(255.0f) + splatAs<V>(0.5f), I);
}

}  // namespace pipette::pipeline
