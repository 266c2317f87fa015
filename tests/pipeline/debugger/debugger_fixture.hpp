// Shared by the debugger's tests: scenes made from shader text, a plain render of them (the
// pixels the debugger must agree with), and a capture of one pixel.
#pragma once
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <string>

#include "pipeline/debugger/debug_session.hpp"
#include "pipeline/debugger/debug_target.hpp"
#include "pipeline/scene/scene_presets.hpp"

namespace pipette::debugger::testing {

namespace pl = pipette::pipeline;

// A full-screen quad shaded by `fragment` (a fragment-only scene, as `pipette render FRAG`).
inline pl::Scene fragmentScene(const std::string& fragment, uint32_t width = 16, uint32_t height = 16,
                               const std::string& path = "zoo.frag") {
  pl::Scene scene = pl::makeFragmentOnlyScene(path);
  scene.objects[0].fragment.text = fragment;
  scene.width = width;
  scene.height = height;
  return scene;
}

// The RGBA8 bytes a plain render (no capture) wrote at PNG pixel (x, y).
inline std::array<uint8_t, 4> plainPixel(const pl::Scene& scene, const pl::SceneRenderOptions& options, uint32_t x,
                                         uint32_t y) {
  pl::SceneRenderer renderer(scene, options);
  std::vector<frontend::Diagnostic> diagnostics;
  EXPECT_TRUE(renderer.prepare(diagnostics)) << frontend::formatDiagnostics(diagnostics);
  pl::SceneImages images;
  std::string error;
  EXPECT_TRUE(renderer.render(images, error)) << error;
  std::array<uint8_t, 4> out{};
  if (!images.image) return out;
  const uint8_t* p = images.image->colorTarget(0).bytes().data() + (size_t(scene.height - 1 - y) * scene.width + x) * 4;
  std::copy_n(p, 4, out.begin());
  return out;
}

inline std::shared_ptr<const Capture> capturePixel(const pl::Scene& scene, uint32_t x, uint32_t y,
                                                   const pl::SceneRenderOptions& options = {},
                                                   std::optional<uint32_t> fragment = std::nullopt) {
  Selection s;
  s.pixel = {x, y};
  s.fragment = fragment;
  CaptureResult r = captureScene(scene, options, s);
  EXPECT_TRUE(r.ok()) << r.error << "\n" << frontend::formatDiagnostics(r.diagnostics);
  return r.capture;
}

inline std::array<uint8_t, 4> unorm(const glm::vec4& c) {
  return {pl::toUnorm8(c.r), pl::toUnorm8(c.g), pl::toUnorm8(c.b), pl::toUnorm8(c.a)};
}

// The final value of output `name` as a vec4 (a vec4 output).
inline glm::vec4 outputVec4(const Capture& c, const std::string& name) {
  for (const NamedValue& v : c.outputs())
    if (v.name == name && v.value.words.size() == 4)
      return {std::bit_cast<float>(v.value.words[0]), std::bit_cast<float>(v.value.words[1]),
              std::bit_cast<float>(v.value.words[2]), std::bit_cast<float>(v.value.words[3])};
  ADD_FAILURE() << "no vec4 output " << name;
  return glm::vec4(0.0f);
}

// The value variable `name` had when the run ended (its last history entry).
inline interp::debug::Value lastValue(const Capture& c, const std::string& name) {
  DebugSession s(std::shared_ptr<const Capture>(&c, [](const Capture*) {}));
  std::string error;
  std::vector<HistoryItem> h = s.history(name, &error);
  EXPECT_FALSE(h.empty()) << name << ": " << error;
  return h.empty() ? interp::debug::Value{} : h.back().value;
}
inline float lastFloat(const Capture& c, const std::string& name, uint32_t component = 0) {
  interp::debug::Value v = lastValue(c, name);
  return component < v.words.size() ? std::bit_cast<float>(v.words[component]) : NAN;
}
inline int32_t lastInt(const Capture& c, const std::string& name, uint32_t component = 0) {
  interp::debug::Value v = lastValue(c, name);
  return component < v.words.size() ? int32_t(v.words[component]) : INT32_MIN;
}

// The zoo's check: the capture's output and `written` are what the plain render wrote, and
// the recorded changes add up to the registers' end values.
inline void expectMatchesRender(const pl::Scene& scene, const Capture& c, uint32_t x, uint32_t y,
                                const pl::SceneRenderOptions& options = {}, const std::string& output = "fragColor") {
  const std::array<uint8_t, 4> plain = plainPixel(scene, options, x, y);
  ASSERT_EQ(c.written.kind, Written::Kind::Color);
  EXPECT_EQ(unorm(c.written.color), plain);
  EXPECT_EQ(unorm(outputVec4(c, output)), plain);
  EXPECT_TRUE(c.lane().inconsistent.empty());
}

}  // namespace pipette::debugger::testing
