// The invocation's introduction and the table of the fragments at the pixel.
#include "pipeline/debugger/repl/pixel_report.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>

#include "interpreter/debug/glsl_value.hpp"

namespace pipette::debugger::repl {

namespace dbg = pipette::interp::debug;

namespace {

std::string formatFloat(float f) { return dbg::formatScalar(interp::ScalarKind::Float, std::bit_cast<uint32_t>(f)); }

std::string fateOf(const pipeline::PixelFragment& f) {
  switch (f.fate) {
    case pipeline::FragmentFate::Written:
      return f.final ? "passed, wrote the final colour" : "passed, covered by a later fragment";
    case pipeline::FragmentFate::DepthFailed: return "failed the depth test";
    case pipeline::FragmentFate::Discarded: return "discarded by the shader";
  }
  return "";
}

}  // namespace

std::string formatColor(const glm::vec4& c) {
  auto byte = [](float f) { return std::to_string(int(std::lround(std::clamp(f, 0.0f, 1.0f) * 255.0f))); };
  return formatVec4(c) + " (" + byte(c.r) + ", " + byte(c.g) + ", " + byte(c.b) + ", " + byte(c.a) + " in the PNG)";
}

std::string formatVec4(const glm::vec4& v) {
  return "vec4(" + formatFloat(v.x) + ", " + formatFloat(v.y) + ", " + formatFloat(v.z) + ", " + formatFloat(v.w) + ")";
}

std::string describeFragments(const Capture& c) {
  std::string out;
  size_t n = c.fragments.size();
  out += std::to_string(n) + (n == 1 ? " fragment" : " fragments") + " reached it, in draw order:\n";
  out += "      fragment  draw  primitive  depth     side   what became of it\n";
  for (size_t i = 0; i < n; ++i) {
    const pipeline::PixelFragment& f = c.fragments[i];
    char row[96];
    std::snprintf(row, sizeof row, "%s%8zu  %4u  %9u  %-8s  %-5s  ", i == c.chosenFragment ? "  => " : "     ", i,
                  f.draw, f.primitive, formatFloat(f.depth).c_str(), f.frontFacing ? "front" : "back");
    out += row + fateOf(f) + "\n";
  }
  for (const pipeline::PixelFragment& f : c.fragments)
    if (f.final) out += "the pixel's final colour: " + formatColor(f.after) + "\n";
  return out;
}

std::string describeInvocation(const Capture& c) {
  if (c.stage == Stage::Vertex)
    return "vertex " + std::to_string(c.vertex) + " of draw " + std::to_string(c.draw) + "; the renderer stored gl_Position = " +
           formatVec4(c.written.color) + "\n";
  std::string out = "pixel " + std::to_string(c.pixel.x) + "," + std::to_string(c.pixel.y) + " of the " +
                    std::to_string(c.width) + "x" + std::to_string(c.height) + " image (x right, y down from the top-left)" +
                    " is gl_FragCoord.xy = vec2(" + formatFloat(c.fragCoord.x) + ", " + formatFloat(c.fragCoord.y) + ")\n";
  out += describeFragments(c);
  const pipeline::PixelFragment& chosen = c.fragments[c.chosenFragment];
  out += "debugging fragment " + std::to_string(c.chosenFragment);
  out += chosen.final ? " (the one you see)" : "";
  out += c.fragments.size() > 1 ? "; --fragment N debugs another\n" : "\n";
  return out;
}

}  // namespace pipette::debugger::repl
