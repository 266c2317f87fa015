// FlushDenormals: MXCSR's FTZ (bit 15) and DAZ (bit 6) on x86; nothing elsewhere.
#include "interpreter/denormals.hpp"

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace pipette::interp {

namespace {
thread_local bool flushing = false;  // an outer FlushDenormals on this thread has set the mode
}  // namespace

FlushDenormals::FlushDenormals() {
  if (flushing) return;
  outermost_ = true;
  flushing = true;
#if defined(__SSE__)
  saved_ = _mm_getcsr();
  _mm_setcsr(saved_ | 0x8040u);
#endif
}

FlushDenormals::~FlushDenormals() {
  if (!outermost_) return;
  flushing = false;
#if defined(__SSE__)
  _mm_setcsr(saved_);
#endif
}

}  // namespace pipette::interp
