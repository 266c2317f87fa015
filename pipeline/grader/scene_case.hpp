// A scene run with a given set of shader files: the scene file's objects whose shader names
// one of the assignment's files get that file's text instead (the submission's, or the
// reference solution's); everything else in the scene (meshes, textures, uniforms, camera)
// is the instructor's. Returns compile diagnostics, a runtime error, or the image.
#pragma once
#include <cstdint>
#include <map>
#include <string>

#include "pipeline/grader/image.hpp"
#include "pipeline/scene/scene.hpp"

namespace pipette::grader {

struct SceneRun {
  bool compiled = false;
  std::vector<std::string> compileErrors;  // one formatted diagnostic each (with caret)
  std::string warnings;
  bool rendered = false;
  std::string runtimeError;  // "phong.frag:23: ..." when a draw failed (instruction budget)
  Image image;
};

// Pixels whose colour the shaders made NaN or infinite (an 8-bit target hides them: NaN
// stores as 0), found by drawing the scene again into a float target.
struct NonFinitePixels {
  uint64_t count = 0;
  uint32_t firstX = 0, firstY = 0;  // GL window coordinates, the first in GL's order
};

// Loads `scenePath` and puts `files` (name -> text) in place of the shaders they name.
pipeline::Scene sceneWithFiles(const std::string& scenePath, const std::map<std::string, std::string>& files);

// Compiles and links (and, with `render`, draws) the scene on one thread, each shader
// invocation under `instructionBudget`.
SceneRun runScene(const pipeline::Scene& scene, uint64_t instructionBudget, bool render);
NonFinitePixels findNonFinitePixels(const pipeline::Scene& scene, uint64_t instructionBudget);

}  // namespace pipette::grader
