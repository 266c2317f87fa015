// Probe arithmetic copied in meaning from piglit-util-gl.c: relative positions are
// truncated (x = fx * width), clamped to the last pixel; rect probes stop at the first bad
// pixel and report it.
#include "pipeline/shader_test/probe.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace pipette::shader_test {

namespace {

struct Region {
  int x, y, w, h;
  bool single;  // a pixel probe (float compare)
};

Region regionOf(const ProbeSpec& p, int width, int height) {
  if (p.all) return {0, 0, width, height, false};
  if (p.relative) {
    // float arithmetic then truncation, as shader_runner's sscanf'd floats times ints.
    int x = int(float(p.x) * float(width)), y = int(float(p.y) * float(height));
    if (!p.rect) return {std::min(x, width - 1), std::min(y, height - 1), 1, 1, true};
    return {x, y, int(float(p.w) * float(width)), int(float(p.h) * float(height)), false};
  }
  if (p.rect) return {int(p.x), int(p.y), int(p.w), int(p.h), false};
  return {int(float(p.x)), int(float(p.y)), 1, 1, true};
}

// glReadPixels outside the framebuffer: undefined in GL; Pipette reads zeros.
std::array<uint8_t, 4> readBytes(const pipeline::ColorTarget& t, int x, int y) {
  if (x < 0 || y < 0 || x >= int(t.width()) || y >= int(t.height())) return {0, 0, 0, 0};
  glm::vec4 v = t.loadPixel(uint32_t(x), uint32_t(y));
  if (t.isUnorm()) return {uint8_t(std::lround(v.x * 255)), uint8_t(std::lround(v.y * 255)),
                           uint8_t(std::lround(v.z * 255)), uint8_t(std::lround(v.w * 255))};
  return {pipeline::toUnorm8(v.x), pipeline::toUnorm8(v.y), pipeline::toUnorm8(v.z), pipeline::toUnorm8(v.w)};
}

std::optional<ProbeFailure> probePixel(const ProbeSpec& p, const Region& r, const std::array<float, 4>& tol,
                                       const pipeline::ColorTarget& t) {
  glm::vec4 v(0.0f);
  if (r.x >= 0 && r.y >= 0 && r.x < int(t.width()) && r.y < int(t.height())) v = t.loadPixel(uint32_t(r.x), uint32_t(r.y));
  if (t.isUnorm()) v = glm::vec4(readBytes(t, r.x, r.y)[0], readBytes(t, r.x, r.y)[1], readBytes(t, r.x, r.y)[2],
                                 readBytes(t, r.x, r.y)[3]) / 255.0f;
  bool pass = true;
  for (int c = 0; c < p.channels; ++c)
    if (std::fabs(v[c] - float(p.expected[size_t(c)])) > tol[size_t(c)]) pass = false;
  if (pass) return std::nullopt;
  ProbeFailure f;
  f.x = r.x;
  f.y = r.y;
  f.channels = p.channels;
  for (int c = 0; c < 4; ++c) {
    f.expected[size_t(c)] = p.expected[size_t(c)];
    f.observed[size_t(c)] = v[c];
  }
  return f;
}

std::optional<ProbeFailure> probeRect(const ProbeSpec& p, const Region& r, const std::array<float, 4>& tol,
                                      const pipeline::ColorTarget& t) {
  std::array<int, 4> tolerance{}, expected{};
  for (int c = 0; c < 4; ++c) {
    tolerance[size_t(c)] = int(std::ceil(tol[size_t(c)] * 255.0f));
    expected[size_t(c)] = uint8_t(int(float(p.expected[size_t(c)]) * 255.0f));  // C's float -> GLubyte
  }
  for (int j = 0; j < r.h; ++j)
    for (int i = 0; i < r.w; ++i) {
      std::array<uint8_t, 4> b = readBytes(t, r.x + i, r.y + j);
      bool pass = true;
      for (int c = 0; c < p.channels; ++c)
        if (std::abs(int(b[size_t(c)]) - expected[size_t(c)]) > tolerance[size_t(c)]) pass = false;
      if (pass) continue;
      ProbeFailure f;
      f.x = r.x + i;
      f.y = r.y + j;
      f.channels = p.channels;
      // Compared as bytes, as piglit's rect probes do, but reported as the file wrote the
      // expected colour (0 to 1), like every other probe.
      for (int c = 0; c < 4; ++c) {
        f.expected[size_t(c)] = p.expected[size_t(c)];
        f.observed[size_t(c)] = b[size_t(c)] / 255.0;
      }
      return f;
    }
  return std::nullopt;
}

}  // namespace

std::optional<ProbeFailure> runProbe(const TestCommand& command, const std::array<float, 4>& tolerance,
                                     const pipeline::ColorTarget& target) {
  const ProbeSpec& p = command.probe;
  Region r = regionOf(p, int(target.width()), int(target.height()));
  std::optional<ProbeFailure> f = r.single ? probePixel(p, r, tolerance, target) : probeRect(p, r, tolerance, target);
  if (f) f->line = command.line;
  return f;
}

std::optional<ProbeFailure> runDepthProbe(const TestCommand& command, const std::array<float, 4>& tolerance,
                                          const pipeline::Framebuffer& framebuffer) {
  const ProbeSpec& p = command.probe;
  const int x = int(p.x), y = int(p.y);
  float depth = 0.0f;
  if (framebuffer.hasDepth() && x >= 0 && y >= 0 && x < int(framebuffer.width()) && y < int(framebuffer.height()))
    depth = framebuffer.depthBuffer().load(uint32_t(x), uint32_t(y));
  if (std::fabs(depth - float(p.expected[0])) <= tolerance[0]) return std::nullopt;
  ProbeFailure f;
  f.line = command.line;
  f.x = x;
  f.y = y;
  f.channels = 1;
  f.depth = true;
  f.expected[0] = p.expected[0];
  f.observed[0] = depth;
  return f;
}

std::string ProbeFailure::format() const {
  auto values = [&](const std::array<double, 4>& v) {
    std::string s = channels > 1 ? "(" : "";
    char buffer[32];
    for (int c = 0; c < channels; ++c) {
      std::snprintf(buffer, sizeof buffer, "%s%.4g", c ? ", " : "", v[size_t(c)]);
      s += buffer;
    }
    return s + (channels > 1 ? ")" : "");
  };
  return "line " + std::to_string(line) + ": probe " + (depth ? "depth " : "") + "at (" + std::to_string(x) + ", " +
         std::to_string(y) + "): expected " + values(expected) + ", observed " + values(observed);
}

}  // namespace pipette::shader_test
