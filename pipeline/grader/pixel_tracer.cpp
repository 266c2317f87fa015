// The tracer the grader gets today: the debugger's pixel capture has not landed on main yet,
// so it answers with the reason. Replacing this file's factory is the whole hook-up.
#include "pipeline/grader/pixel_tracer.hpp"

namespace pipette::grader {
namespace {

class UnavailableTracer final : public PixelTracer {
 public:
  std::optional<std::vector<TraceStep>> traceFragment(const pipeline::Scene&, uint32_t, uint32_t, std::string& why) override {
    why = "no shader trace: this build of Pipette has no pixel capture yet";
    return std::nullopt;
  }
};

}  // namespace

std::unique_ptr<PixelTracer> makePixelTracer() { return std::make_unique<UnavailableTracer>(); }

}  // namespace pipette::grader
