// Default placements for the command-line scenes. The camera sits about 20 degrees above the
// equator so a plane is seen from above and a cube shows its top, as a student expects of a
// first render.
#include "pipeline/scene/scene_presets.hpp"

namespace pipette::pipeline {

std::optional<MeshSpec> meshSpecFromName(const std::string& name) {
  MeshSpec spec;
  if (name == "sphere" || name == "cube" || name == "torus" || name == "plane") {
    spec.shape = name;
    return spec;
  }
  if (name.size() > 4 && (name.ends_with(".obj") || name.ends_with(".OBJ"))) {
    spec.shape = "obj";
    spec.objPath = name;
    return spec;
  }
  return std::nullopt;
}

Scene makeShaderPairScene(const std::string& vertexPath, const std::string& fragmentPath, const MeshSpec& mesh) {
  Scene scene;
  scene.width = kDefaultWidth;
  scene.height = kDefaultHeight;
  scene.camera.position = {0.0f, 1.2f, 3.5f};
  SceneObject o;
  o.name = "object";
  o.mesh = mesh;
  o.vertex.path = vertexPath;
  o.fragment.path = fragmentPath;
  if (mesh.shape == "cube") o.transform.rotateDegrees = {0.0f, 30.0f, 0.0f};
  if (mesh.shape == "torus") o.transform.rotateDegrees = {40.0f, 0.0f, 0.0f};
  scene.objects.push_back(std::move(o));
  return scene;
}

Scene makeFragmentOnlyScene(const std::string& fragmentPath) {
  Scene scene;
  scene.width = kDefaultWidth;
  scene.height = kDefaultHeight;
  scene.background = {0.0f, 0.0f, 0.0f, 1.0f};
  SceneObject o;
  o.name = "full-screen quad";
  o.mesh.shape = "fullscreen";
  o.fragment.path = fragmentPath;
  o.color = std::nullopt;
  o.depth.testEnable = false;
  o.depth.writeMask = false;
  scene.objects.push_back(std::move(o));
  return scene;
}

}  // namespace pipette::pipeline
