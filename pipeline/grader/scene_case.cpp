// Scenes with substituted shaders, compiled and drawn the way `pipette render` does.
#include "pipeline/grader/scene_case.hpp"

#include <filesystem>

#include "frontend/diagnostic.hpp"
#include "pipeline/scene_file.hpp"
#include "pipeline/scene_renderer.hpp"

namespace pipette::grader {
namespace {

void substitute(pipeline::ShaderRef& ref, const std::map<std::string, std::string>& files) {
  if (ref.path.empty() || ref.text) return;
  auto it = files.find(std::filesystem::path(ref.path).filename().string());
  if (it == files.end()) return;
  ref.path = it->first;  // diagnostics name the student's file as the student knows it
  ref.text = it->second;
}

}  // namespace

pipeline::Scene sceneWithFiles(const std::string& scenePath, const std::map<std::string, std::string>& files) {
  pipeline::Scene scene = pipeline::loadSceneFile(scenePath);
  for (pipeline::SceneObject& o : scene.objects) substitute(o.vertex, files), substitute(o.fragment, files);
  return scene;
}

SceneRun runScene(const pipeline::Scene& scene, uint64_t instructionBudget, bool render) {
  SceneRun run;
  pipeline::SceneRenderOptions options;
  options.threads = 1;
  options.warnUnfed = false;
  (void)instructionBudget;  // TODO(grader): SceneRenderOptions gains the budget with the house move
  pipeline::SceneRenderer renderer(scene, options);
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

}  // namespace pipette::grader
