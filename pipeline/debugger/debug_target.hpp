// DebugTarget: what to debug and how to get there. From the same inputs `pipette render` takes
// (a Scene and SceneRenderOptions, see pipeline/cli/render_options.hpp) or a .shader_test
// file, plus the selection (--pixel X,Y in PNG coordinates, --fragment N, --vertex N,
// --draw N), it renders the scene with the unoptimized SPIR-V and a TraceRecorder attached
// to the batches that shade the fragments at the pixel (or run the chosen vertex), then keeps
// the chosen fragment's recording (the visible one by default). Exactness by construction:
// the same draws on the same engine; the recorder only observes.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "pipeline/debugger/capture.hpp"
#include "pipeline/scene/scene.hpp"
#include "pipeline/scene/scene_renderer.hpp"

namespace pipette::debugger {

struct Selection {
  Stage stage = Stage::Fragment;
  PixelCoord pixel;                 // fragment stage: PNG coordinates
  std::optional<uint32_t> fragment; // --fragment N: index in Capture::fragments; default the visible one
  uint32_t vertex = 0;              // vertex stage: --vertex N
  uint32_t draw = 0;                // --draw N: which draw (scene object / shader_test draw command)
};

struct CaptureResult {
  std::shared_ptr<const Capture> capture;       // set on success
  std::vector<frontend::Diagnostic> diagnostics;  // compile errors and warnings (file:line:col)
  std::string error;  // when there is no capture: what went wrong, for the student
                      // ("pixel 900,10 is outside the 800x600 image", "no fragment reached
                      // pixel 3,4: the background colour is there")
  bool ok() const { return capture != nullptr; }
};

// A scene (shader pair on a mesh, fragment-only Shadertoy / Book of Shaders, a scene file), as
// `pipette render` builds it. `options.optimize` is ignored: debugging uses unoptimized SPIR-V.
CaptureResult captureScene(const pipeline::Scene& scene, const pipeline::SceneRenderOptions& options,
                           const Selection& selection);
// A piglit .shader_test: its [test] commands run as `pipette shader-test` runs them; the pixel
// names a pixel of its window (PNG coordinates of the window), --draw N its N-th draw command.
CaptureResult captureShaderTest(const std::string& path, const Selection& selection);

// "--pixel X,Y": two whole numbers; nullopt if the text is not of that form.
std::optional<PixelCoord> parsePixel(const std::string& text);

}  // namespace pipette::debugger
