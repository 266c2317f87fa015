// The seam to the debugger: the student's (and the reference's) shader recorded at one pixel,
// as a list of TraceSteps. The grader asks a PixelTracer; the debugger's pixel capture
// (pipeline/debugger's captureScene, design decision 5) is what implements it; when no trace
// can be had, the explanation carries the region, the worst pixels and the crop without one.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/grader/grade_result.hpp"

namespace pipette::pipeline {
struct Scene;
}

namespace pipette::grader {

class PixelTracer {
 public:
  virtual ~PixelTracer() = default;
  // The fragment shader of the last draw that wrote pixel (x, y) (GL window coordinates) of
  // `scene`, every statement with the value it produced; nullopt with `why` when no trace
  // can be had.
  virtual std::optional<std::vector<TraceStep>> traceFragment(const pipeline::Scene& scene, uint32_t x, uint32_t y,
                                                              std::string& why) = 0;
};

std::unique_ptr<PixelTracer> makePixelTracer();

}  // namespace pipette::grader
