// The options `pipette render` and `pipette debug` share: the shader or scene files with their
// positional images and mesh, --mesh, --size, --set, --texture, --filter, --wrap, --time,
// --mouse and --threads; their checking; and the Scene and SceneRenderOptions they make. So
// debugging takes exactly what rendering takes.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/vec2.hpp>

#include "pipeline/scene/scene.hpp"
#include "pipeline/scene/scene_renderer.hpp"

namespace pipette::cli {

// The shared options as typed, and what they mean once checked (checkRenderInputs).
struct RenderInputs {
  std::string command = "render";       // the command's name, for messages ("debug")
  std::vector<std::string> positional;  // shaders or a scene, images and a mesh, as given
  std::string meshName, sizeText, timeText, mouseText, threadsText, filter, wrap;
  std::vector<std::string> setTexts, textureArgs;
  // Checked:
  std::vector<std::string> files, images;  // shader or scene files; positional images
  std::optional<std::pair<uint32_t, uint32_t>> size;
  std::vector<pipeline::UniformSetting> sets;
  std::optional<float> time;
  std::optional<glm::vec2> mouse;
  unsigned threads = 0;
};

// The positional FILE option (first, as render lists it).
void addRenderFileOption(CLI::App& command, RenderInputs& inputs);
// --mesh, --size, --set, --texture, --filter, --wrap, --time, --mouse, --threads, in that order.
void addRenderInputOptions(CLI::App& command, RenderInputs& inputs);

// Checks the values and sorts the positional files (images bind samplers in order, a .obj is
// the mesh, the rest are shaders or a scene file). Throws UsageError (commands.hpp).
void checkRenderInputs(RenderInputs& inputs);
// --texture and the positional images, --filter and --wrap applied. Throws UsageError.
std::vector<pipeline::TextureSpec> buildTextureSpecs(const RenderInputs& inputs);
// The scene the files name (the demo when there are none), with --size, --time and --mouse
// applied; nullopt when a scene file is wrong: its message (file:line) goes to `error` when
// given, else to stderr. Throws UsageError for files that do not go together.
std::optional<pipeline::Scene> buildScene(const RenderInputs& inputs, std::string* error = nullptr);
// threads, --set and the textures as SceneRenderOptions (the rest left at their defaults).
pipeline::SceneRenderOptions renderOptionsFor(const RenderInputs& inputs);

bool isSceneFile(const std::string& path);
bool isImageFile(const std::string& path);

}  // namespace pipette::cli
