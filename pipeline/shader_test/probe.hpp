// piglit's probes on the colour buffer: single pixels read back as floats and compared with
// `tolerance` (default 0.01 a channel), rectangles and the whole window compared as bytes
// against the truncated expected bytes with tolerance ceil(t * 255), origin bottom-left.
#pragma once
#include <array>
#include <optional>
#include <string>

#include "pipeline/framebuffer.hpp"
#include "pipeline/shader_test/test_command.hpp"

namespace pipette::shader_test {

struct ProbeFailure {
  int line = 0;
  int x = 0, y = 0;
  int channels = 4;
  bool depth = false;  // probe depth: one value, the depth
  std::array<double, 4> expected{}, observed{};
  std::string format() const;
};

// Runs one probe command; nullopt when it passes.
std::optional<ProbeFailure> runProbe(const TestCommand& command, const std::array<float, 4>& tolerance,
                                     const pipeline::ColorTarget& target);
// `probe depth x y d`: |depth - d| must not exceed tolerance[0] (piglit_probe_pixel_depth).
std::optional<ProbeFailure> runDepthProbe(const TestCommand& command, const std::array<float, 4>& tolerance,
                                          const pipeline::Framebuffer& framebuffer);

}  // namespace pipette::shader_test
