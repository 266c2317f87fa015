// Denormal flushing for shader execution. GPUs (and llvmpipe) flush denormal floats to zero,
// in results (FTZ) and operands (DAZ); GLSL allows it and shaders that test for underflow
// expect it. A FlushDenormals object sets both for its lifetime on this thread and restores
// the previous mode after, so host code around the interpreter keeps IEEE behaviour.
//
// Scopes nest: an inner one finds the mode already set and does nothing. Changing the x86
// control register stalls the pipeline (tens of cycles per change), so callers that run
// many batches in a row (the renderer's tile workers) open one scope around all of them and
// Batch::run's own scope then costs a thread-local test.
#pragma once

namespace pipette::interp {

class FlushDenormals {
 public:
  FlushDenormals();
  ~FlushDenormals();
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;

 private:
  unsigned saved_ = 0;
  bool outermost_ = false;
};

}  // namespace pipette::interp
