// Transcendental functions over whole lane arrays. With AVX2 they call glibc's libmvec
// (8 floats a call, at most 4 ULP of error, inside GLSL's precision requirements); without,
// the C library one value at a time. Either way every lane takes the same path, so results
// do not depend on batching or thread count.
#pragma once
#include <cmath>
#include <cstddef>

#if defined(PIPETTE_USE_LIBMVEC)
#include <immintrin.h>
extern "C" {
__m256 _ZGVdN8v_sinf(__m256);
__m256 _ZGVdN8v_cosf(__m256);
__m256 _ZGVdN8v_tanf(__m256);
__m256 _ZGVdN8v_asinf(__m256);
__m256 _ZGVdN8v_acosf(__m256);
__m256 _ZGVdN8v_atanf(__m256);
__m256 _ZGVdN8v_sinhf(__m256);
__m256 _ZGVdN8v_coshf(__m256);
__m256 _ZGVdN8v_tanhf(__m256);
__m256 _ZGVdN8v_asinhf(__m256);
__m256 _ZGVdN8v_acoshf(__m256);
__m256 _ZGVdN8v_atanhf(__m256);
__m256 _ZGVdN8v_expf(__m256);
__m256 _ZGVdN8v_logf(__m256);
__m256 _ZGVdN8v_exp2f(__m256);
__m256 _ZGVdN8v_log2f(__m256);
__m256 _ZGVdN8vv_powf(__m256, __m256);
__m256 _ZGVdN8vv_atan2f(__m256, __m256);
}
#define PIPETTE_VECTOR_UNARY(name, scalar, vector)                           \
  inline void name(const float* x, float* out, size_t n) {                   \
    size_t i = 0;                                                            \
    for (; i + 8 <= n; i += 8) _mm256_storeu_ps(out + i, vector(_mm256_loadu_ps(x + i))); \
    for (; i < n; ++i) out[i] = scalar(x[i]);                                \
  }
#define PIPETTE_VECTOR_BINARY(name, scalar, vector)                                  \
  inline void name(const float* x, const float* y, float* out, size_t n) {           \
    size_t i = 0;                                                                    \
    for (; i + 8 <= n; i += 8)                                                       \
      _mm256_storeu_ps(out + i, vector(_mm256_loadu_ps(x + i), _mm256_loadu_ps(y + i))); \
    for (; i < n; ++i) out[i] = scalar(x[i], y[i]);                                  \
  }
#else
#define PIPETTE_VECTOR_UNARY(name, scalar, vector) \
  inline void name(const float* x, float* out, size_t n) { for (size_t i = 0; i < n; ++i) out[i] = scalar(x[i]); }
#define PIPETTE_VECTOR_BINARY(name, scalar, vector)                        \
  inline void name(const float* x, const float* y, float* out, size_t n) { \
    for (size_t i = 0; i < n; ++i) out[i] = scalar(x[i], y[i]);            \
  }
#endif

namespace pipette::interp::vmath {

PIPETTE_VECTOR_UNARY(sin, std::sin, _ZGVdN8v_sinf)
PIPETTE_VECTOR_UNARY(cos, std::cos, _ZGVdN8v_cosf)
PIPETTE_VECTOR_UNARY(tan, std::tan, _ZGVdN8v_tanf)
PIPETTE_VECTOR_UNARY(asin, std::asin, _ZGVdN8v_asinf)
PIPETTE_VECTOR_UNARY(acos, std::acos, _ZGVdN8v_acosf)
PIPETTE_VECTOR_UNARY(atan, std::atan, _ZGVdN8v_atanf)
PIPETTE_VECTOR_UNARY(sinh, std::sinh, _ZGVdN8v_sinhf)
PIPETTE_VECTOR_UNARY(cosh, std::cosh, _ZGVdN8v_coshf)
PIPETTE_VECTOR_UNARY(tanh, std::tanh, _ZGVdN8v_tanhf)
PIPETTE_VECTOR_UNARY(asinh, std::asinh, _ZGVdN8v_asinhf)
PIPETTE_VECTOR_UNARY(acosh, std::acosh, _ZGVdN8v_acoshf)
PIPETTE_VECTOR_UNARY(atanh, std::atanh, _ZGVdN8v_atanhf)
PIPETTE_VECTOR_UNARY(exp, std::exp, _ZGVdN8v_expf)
PIPETTE_VECTOR_UNARY(log, std::log, _ZGVdN8v_logf)
PIPETTE_VECTOR_UNARY(exp2, std::exp2, _ZGVdN8v_exp2f)
PIPETTE_VECTOR_UNARY(log2, std::log2, _ZGVdN8v_log2f)
PIPETTE_VECTOR_BINARY(pow, std::pow, _ZGVdN8vv_powf)
PIPETTE_VECTOR_BINARY(atan2, std::atan2, _ZGVdN8vv_atan2f)

}  // namespace pipette::interp::vmath

#undef PIPETTE_VECTOR_UNARY
#undef PIPETTE_VECTOR_BINARY
