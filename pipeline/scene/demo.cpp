// The demo scene and the lookup of embedded example shaders. The sphere is deliberately
// coarse (16 stacks): fine enough to look round, coarse enough that flat shading shows its
// facets and Gouraud shading visibly smears the highlight between vertices.
#include "pipeline/scene/demo.hpp"

#include <string>

#include "pipeline/scene/example_shaders.hpp"

namespace pipette::pipeline {

const ExampleShader* findExampleShader(std::string_view path) {
  for (const ExampleShader& s : exampleShaders())
    if (s.path == path) return &s;
  return nullptr;
}

namespace {

ShaderRef embedded(const std::string& name) {
  const ExampleShader* s = findExampleShader("examples/" + name);
  // The paths diagnostics would name: where the student finds the file in the repository.
  return ShaderRef{"shaders/examples/" + name, s ? std::optional<std::string>(std::string(s->text)) : std::nullopt};
}

}  // namespace

Scene makeDemoScene(uint32_t width, uint32_t height) {
  Scene scene;
  scene.width = width;
  scene.height = height;
  uint32_t panel = width / 3;
  scene.background = {0.10f, 0.11f, 0.14f, 1.0f};
  scene.camera.position = {0.0f, 0.0f, 3.6f};
  scene.camera.fovYDegrees = 40.0f;
  // Toward the light: up, left and in front, so the highlight sits up-left of centre where
  // all three panels show it against the lit side.
  scene.lights = {Light{LightKind::Directional, {-0.5f, 0.6f, 0.75f}, {}, {1.0f, 1.0f, 1.0f}}};
  scene.ambient = glm::vec3(0.10f);
  const char* models[3][2] = {{"flat", "FLAT"}, {"gouraud", "GOURAUD"}, {"phong", "PHONG"}};
  for (uint32_t i = 0; i < 3; ++i) {
    SceneObject o;
    o.name = models[i][0];
    o.label = models[i][1];
    o.mesh.shape = "sphere";
    o.mesh.detail = 16;
    o.vertex = embedded(std::string(models[i][0]) + ".vert");
    o.fragment = embedded(std::string(models[i][0]) + ".frag");
    o.color = glm::vec3(0.85f, 0.38f, 0.18f);
    o.shininess = 80.0f;
    o.transform.rotateDegrees = {15.0f, 0.0f, 0.0f};  // tip the pole toward the camera a little
    uint32_t panelWidth = i == 2 ? width - 2 * panel : panel;
    o.viewport = Viewport{float(i * panel), 0.0f, float(panelWidth), float(height)};
    o.raster.cullMode = CullMode::Back;
    scene.objects.push_back(std::move(o));
  }
  return scene;
}

}  // namespace pipette::pipeline
