// Warnings after a draw whose picture is silently wrong although every shader compiled and ran:
// a draw in which no triangle reached a pixel (all outside the view volume, or all culled), and
// fragments that wrote NaN or infinity (an 8-bit image stores them as black or white), with the
// `pipette debug --pixel X,Y` command that shows why for the first such pixel.
#pragma once
#include <string>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/glsl_compiler.hpp"
#include "pipeline/renderer.hpp"
#include "pipeline/state.hpp"

namespace pipette::pipeline {

// One draw as it was made: its shaders, its culling, its counts.
struct DrawnObject {
  const frontend::CompiledShader* vertexShader = nullptr;
  const frontend::CompiledShader* fragmentShader = nullptr;
  CullMode cullMode = CullMode::None;
  DrawStats stats;
};

// The warnings for the draws into an image `imageHeight` pixels tall. `debugCommand` is the
// command line that debugs the same render, without --pixel ("pipette debug a.vert a.frag").
std::vector<frontend::Diagnostic> pictureWarnings(const std::vector<DrawnObject>& draws, uint32_t imageHeight,
                                                  const std::string& debugCommand);

// The line and column of the first assignment to gl_Position in `text` (0, 0 when none).
std::pair<int, int> findPositionWrite(const std::string& text);

}  // namespace pipette::pipeline
