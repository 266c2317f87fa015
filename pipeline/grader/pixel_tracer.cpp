// The grader's PixelTracer on the debugger's capture (pipeline/debugger): the scene rendered
// with the recorder on the visible fragment of the pixel, and every recorded change of a
// variable as a TraceStep (file, line, the name written, its new value as GLSL prints it).
#include "pipeline/grader/pixel_tracer.hpp"

#include "interpreter/debug/glsl_value.hpp"
#include "pipeline/debugger/debug_target.hpp"

namespace pipette::grader {
namespace {

namespace dbg = pipette::interp::debug;

std::vector<TraceStep> stepsOf(const debugger::Capture& c) {
  std::vector<TraceStep> out;
  const dbg::LaneRecording& r = c.lane();
  for (const dbg::Step& s : r.steps)
    for (uint32_t k = s.firstChange; k < s.firstChange + s.changeCount; ++k) {
      const dbg::Change& change = r.changes[k];
      const dbg::Variable& v = r.debugInfo().variables[change.variable];
      if (v.temporary) continue;
      const dbg::Value after = r.changeAfter(change);
      TraceStep t;
      t.file = c.fileOf(s.line);
      t.line = int(c.lineNumberOf(s.line));
      t.variable = v.name + change.path;
      t.value = dbg::formatValue(after, 8);
      t.nan = dbg::hasNanOrInf(after.type, after.words);
      out.push_back(std::move(t));
    }
  return out;
}

class CaptureTracer final : public PixelTracer {
 public:
  std::optional<std::vector<TraceStep>> traceFragment(const pipeline::Scene& scene, uint32_t x, uint32_t y,
                                                      std::string& why) override {
    if (x >= scene.width || y >= scene.height) {
      why = "no shader trace: pixel outside the image";
      return std::nullopt;
    }
    debugger::Selection s;
    s.pixel = {x, scene.height - 1 - y};  // window rows count up; the capture takes PNG rows
    debugger::CaptureResult r = debugger::captureScene(scene, {}, s);
    if (!r.ok()) {
      why = "no shader trace: " + r.error;
      return std::nullopt;
    }
    return stepsOf(*r.capture);
  }
};

}  // namespace

std::unique_ptr<PixelTracer> makePixelTracer() { return std::make_unique<CaptureTracer>(); }

}  // namespace pipette::grader
