// pipette-debugger-bench: the debugger's speed targets, each against an anchor measured in the
// same run: (1) a debug session of a 1024x1024 frame, from the scene to the answer of its first
// command (one render with the recorder on the pixel's fragments), against one plain render
// of the same frame; (2) the --trace JSON of a
// 1,000-iteration loop, capture to text, against a plain render of the same image.
// Usage: pipette-debugger-bench [--repeat N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "pipeline/debugger/debug_session.hpp"
#include "pipeline/debugger/debug_target.hpp"
#include "pipeline/debugger/trace_json.hpp"
#include "pipeline/scene/scene_presets.hpp"

namespace {

using namespace pipette;
namespace pl = pipette::pipeline;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

pl::Scene fragmentScene(const std::string& text, uint32_t size) {
  pl::Scene scene = pl::makeFragmentOnlyScene("bench.frag");
  scene.objects[0].fragment.text = text;
  scene.width = scene.height = size;
  return scene;
}

double plainRender(const pl::Scene& scene) {
  const auto start = Clock::now();
  pl::SceneRenderer renderer(scene, {});
  std::vector<frontend::Diagnostic> diagnostics;
  pl::SceneImages images;
  std::string error;
  if (!renderer.prepare(diagnostics) || !renderer.render(images, error)) std::fprintf(stderr, "render failed\n");
  return msSince(start);
}

// From the scene to the session's answer to `break 6` + `continue` + `print acc`.
double firstCommand(const pl::Scene& scene) {
  const auto start = Clock::now();
  debugger::Selection s;
  s.pixel = {scene.width / 2, scene.height / 2};
  debugger::CaptureResult r = debugger::captureScene(scene, {}, s);
  if (!r.ok()) return std::fprintf(stderr, "capture failed: %s\n", r.error.c_str()), 0.0;
  debugger::DebugSession session(r.capture);
  session.addBreakpoint("6");
  session.continueForward();
  if (!session.evaluate("acc").ok) std::fprintf(stderr, "print failed\n");
  return msSince(start);
}

double trace(const pl::Scene& scene, size_t& bytes, size_t& steps) {
  const auto start = Clock::now();
  debugger::Selection s;
  s.pixel = {1, 1};
  debugger::CaptureResult r = debugger::captureScene(scene, {}, s);
  if (!r.ok()) return std::fprintf(stderr, "capture failed: %s\n", r.error.c_str()), 0.0;
  bytes = debugger::traceJson(*r.capture).dump(1).size();
  steps = r.capture->lane().steps.size();
  return msSince(start);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

const char* kPhongLike =
    "#version 330 core\nout vec4 fragColor;\nuniform vec2 iResolution;\nvoid main() {\n"
    "  vec2 uv = gl_FragCoord.xy / 1024.0; float acc = 0.0;\n"
    "  for (int i = 0; i < 8; ++i) { acc += sin(uv.x * float(i)) * cos(uv.y * float(i)); }\n"
    "  vec3 n = normalize(vec3(uv - 0.5, 0.5)); float d = max(dot(n, normalize(vec3(1.0))), 0.0);\n"
    "  fragColor = vec4(vec3(d) + acc * 0.05, 1.0);\n}\n";

const char* kLoop =
    "#version 330 core\nout vec4 fragColor;\nvoid main() {\n  float acc = 0.0;\n"
    "  for (int i = 0; i < 1000; ++i) {\n    acc += float(i) * 0.001;\n  }\n"
    "  fragColor = vec4(fract(acc), 0.0, 0.0, 1.0);\n}\n";

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  CLI::App app("pipette-debugger-bench: the debugger's first-command latency on a 1024x1024 frame and the\n"
               "--trace of a 1,000-iteration loop, each against a plain render measured in the same run.",
               "pipette-debugger-bench");
  app.add_option("--repeat", repeat, "runs of each measurement; medians are printed (default 3)")->type_name("N");
  CLI11_PARSE(app, argc, argv);
  repeat = std::max(1, repeat);
  const pl::Scene big = fragmentScene(kPhongLike, 1024);
  const pl::Scene loop = fragmentScene(kLoop, 64);
  std::vector<double> render, first, renderLoop, traced;
  size_t bytes = 0, steps = 0;
  for (int k = 0; k < repeat; ++k) {  // interleaved, so load changes hit both alike
    render.push_back(plainRender(big));
    first.push_back(firstCommand(big));
    renderLoop.push_back(plainRender(loop));
    traced.push_back(trace(loop, bytes, steps));
  }
  std::printf("1024x1024 session, scene to first answer: %.0f ms (plain render %.0f ms; ratio %.2f; target < 1000 ms)\n",
              median(first), median(render), median(first) / median(render));
  std::printf("--trace of a 1,000-iteration loop (%zu steps, %zu bytes of JSON): %.0f ms (plain 64x64 render %.0f ms; "
              "target < 1000 ms)\n",
              steps, bytes, median(traced), median(renderLoop));
  return 0;
}
