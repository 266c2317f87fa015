// Reference renders and reference PNGs.
#include "pipeline/grader/reference_images.hpp"

#include <filesystem>

#include "pipeline/grader/scene_case.hpp"
#include "pipeline/grader/submission_files.hpp"
#include "pipeline/assets/image_io.hpp"
#include "pipeline/scene/scene_file.hpp"

namespace pipette::grader {
namespace {

Image renderReference(const Assignment& a, const TestSpec& t, const std::map<std::string, std::string>& files) {
  SceneRun run = runScene(sceneWithFiles(t.scene, files), t.limits.instructions, true);
  std::string where = a.path + ":" + std::to_string(t.line) + ": test '" + t.name + "': ";
  if (!run.compiled) {
    std::string all;
    for (const std::string& e : run.compileErrors) all += e;
    throw ReferenceError(where + "the reference solution does not compile:\n" + all);
  }
  if (!run.rendered) throw ReferenceError(where + "the reference solution does not render: " + run.runtimeError);
  return run.image;
}

// Every scene must load and use at least one of the submission's files, or the test would
// grade the instructor's shaders.
void checkScene(const Assignment& a, const TestSpec& t) {
  pipeline::Scene scene;
  try {
    scene = pipeline::loadSceneFile(t.scene);
  } catch (const std::exception& e) {
    throw ReferenceError(std::string(e.what()) + "\n" + a.path + ":" + std::to_string(t.line) + ": (test '" + t.name + "' uses it)");
  }
  for (const pipeline::SceneObject& o : scene.objects)
    for (const pipeline::ShaderRef* ref : {&o.vertex, &o.fragment})
      for (const std::string& f : a.files)
        if (!ref->path.empty() && std::filesystem::path(ref->path).filename() == f) return;
  throw ReferenceError(a.path + ":" + std::to_string(t.line) + ": test '" + t.name + "': its scene " + t.scene +
                       " uses none of the submission's files (its shaders must be named like one of: " + a.files[0] + ", ...)");
}

}  // namespace

ReferenceImages::ReferenceImages(const Assignment& a) {
  for (const TestSpec& t : a.tests)
    if (!t.scene.empty()) checkScene(a, t);
  if (!a.referenceDir.empty()) {
    SubmissionFiles ref = readSubmissionFiles(a, a.referenceDir);
    if (!ref.complete()) throw ReferenceError(a.path + ": the reference solution in " + a.referenceDir + " is incomplete: " + ref.errors[0]);
    referenceFiles_ = ref.contents;
  }
  for (const TestSpec& t : a.tests) {
    if (!t.rendersImage() || !t.probes.empty()) continue;
    if (!t.expectedImage.empty()) {
      try {
        images_[t.name] = imageFromPng(pipeline::readPng(t.expectedImage));
      } catch (const std::exception& e) {
        throw ReferenceError(a.path + ":" + std::to_string(t.line) + ": test '" + t.name + "': " + e.what());
      }
    } else {
      images_[t.name] = renderReference(a, t, referenceFiles_);
    }
  }
}

const Image* ReferenceImages::find(const std::string& testName) const {
  auto it = images_.find(testName);
  return it == images_.end() ? nullptr : &it->second;
}

}  // namespace pipette::grader
