// Scenes with substituted shaders, compiled and drawn the way `pipette render` does.
#include "pipeline/grader/scene_case.hpp"

#include <cmath>
#include <filesystem>
#include <span>

#include "frontend/diagnostic.hpp"
#include "pipeline/scene/scene_file.hpp"
#include "pipeline/scene/scene_renderer.hpp"

namespace pipette::grader {
namespace {

void substitute(pipeline::ShaderRef& ref, const std::map<std::string, std::string>& files) {
  if (ref.path.empty() || ref.text) return;
  auto it = files.find(std::filesystem::path(ref.path).filename().string());
  if (it == files.end()) return;
  ref.path = it->first;  // diagnostics name the student's file as the student knows it
  ref.text = it->second;
}

pipeline::SceneRenderOptions gradingOptions(uint64_t instructionBudget) {
  pipeline::SceneRenderOptions options;
  options.threads = 1;  // the batch runs submissions side by side; a test is one thread
  options.warnUnfed = false;
  options.instructionBudget = instructionBudget;
  return options;
}

}  // namespace

pipeline::Scene sceneWithFiles(const std::string& scenePath, const std::map<std::string, std::string>& files) {
  pipeline::Scene scene = pipeline::loadSceneFile(scenePath);
  for (pipeline::SceneObject& o : scene.objects) substitute(o.vertex, files), substitute(o.fragment, files);
  return scene;
}

SceneRun runScene(const pipeline::Scene& scene, uint64_t instructionBudget, bool render) {
  SceneRun run;
  pipeline::SceneRenderer renderer(scene, gradingOptions(instructionBudget));
  std::vector<frontend::Diagnostic> diagnostics;
  run.compiled = renderer.prepare(diagnostics);
  for (const frontend::Diagnostic& d : diagnostics) {
    if (d.severity == frontend::Severity::Error) run.compileErrors.push_back(frontend::formatDiagnostic(d));
    else run.warnings += frontend::formatDiagnostic(d);
  }
  if (!run.compiled || !render) return run;
  pipeline::SceneImages images;
  run.rendered = renderer.render(images, run.runtimeError);
  if (run.rendered) run.image = imageFromColorTarget(images.image->colorTarget(0));
  return run;
}

NonFinitePixels findNonFinitePixels(const pipeline::Scene& scene, uint64_t instructionBudget) {
  pipeline::SceneRenderOptions options = gradingOptions(instructionBudget);
  options.floatTarget = true;
  pipeline::SceneRenderer renderer(scene, options);
  std::vector<frontend::Diagnostic> diagnostics;
  pipeline::SceneImages images;
  std::string error;
  NonFinitePixels found;
  if (!renderer.prepare(diagnostics) || !renderer.render(images, error)) return found;
  const pipeline::ColorTarget& target = images.image->colorTarget(0);
  std::span<const float> floats = target.floats();  // bottom row first: GL's order
  for (size_t i = 0; i < size_t(target.width()) * target.height(); ++i) {
    bool finite = true;
    for (int c = 0; c < 4; ++c) finite = finite && std::isfinite(floats[i * 4 + c]);
    if (finite) continue;
    if (found.count++ == 0) found.firstX = uint32_t(i % target.width()), found.firstY = uint32_t(i / target.width());
  }
  return found;
}

}  // namespace pipette::grader
