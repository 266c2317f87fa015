// Draws a Scene: compiles and links each object's shaders (Shadertoy wrapping and a generated
// vertex shader for full-screen objects), builds its mesh, binds attributes, fills each stage's
// uniform blocks (built-in values, then the scene's, then --set), binds textures to samplers
// by name, and runs the draws in order
// into one framebuffer, with the teaching views on request.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "pipeline/framebuffer.hpp"
#include "pipeline/assets/mesh.hpp"
#include "pipeline/program.hpp"
#include "pipeline/renderer.hpp"
#include "pipeline/scene/scene.hpp"
#include "pipeline/scene/texture_binder.hpp"

namespace pipette::pipeline {

struct SceneRenderOptions {
  unsigned threads = 0;                  // 0: one per hardware thread
  bool optimize = false;                 // spirv-opt before running (keeps the same pixels)
  std::vector<UniformSetting> overrides;  // --set: every object, after the scene's values
  bool wireframe = false;                // also draw the edges over a copy of the image
  bool overdraw = false;                 // count shaded fragments per pixel
  bool warnUnfed = true;                 // warn about declared uniforms nothing feeds
  std::vector<TextureSpec> textures;     // --texture and positional images: every object, last
  uint64_t instructionBudget = 0;        // per shader invocation; 0: the renderer's default
  // Render into a float colour target, so NaN and Inf the shaders write are kept (the grader
  // counts them); the 8-bit picture is then the target converted as an RGBA8 store would.
  bool floatTarget = false;
};

struct SceneImages {
  std::optional<Framebuffer> image;      // colour + depth
  std::optional<Framebuffer> wireframe;  // the image with edges drawn over it
  std::vector<uint32_t> overdraw;        // width * height counts, bottom row first
  DrawStats stats;                       // summed over the draws
  size_t draws = 0;
};

class SceneRenderer {
 public:
  SceneRenderer(Scene scene, SceneRenderOptions options);
  ~SceneRenderer();

  // Compiles, links and binds everything. Errors and warnings (file:line) go to
  // `diagnostics`; false when any is an error (nothing can be drawn then).
  bool prepare(std::vector<frontend::Diagnostic>& diagnostics);
  // Draws the prepared scene; false with `error` when a draw fails (a shader that runs past
  // its instruction budget, named by file and line).
  bool render(SceneImages& out, std::string& error);

  const Scene& scene() const { return scene_; }
  // Debug runs: render() hands `capture` to its Renderer (draw_capture.hpp); draw k is
  // object k. Null (the default): none.
  void setCapture(DrawCapture* capture) { capture_ = capture; }
  size_t objectCount() const { return objects_.size(); }
  // The program object `index` was drawn with (after prepare()).
  const ShaderProgram& programOf(size_t index) const;

 private:
  struct Prepared;
  bool prepareObject(const SceneObject& object, std::vector<frontend::Diagnostic>& diagnostics);
  bool bindTextures(std::vector<frontend::Diagnostic>& diagnostics);
  bool drawWireframe(SceneImages& out, Renderer& renderer, std::string& error);

  Scene scene_;
  SceneRenderOptions options_;
  std::vector<std::unique_ptr<Prepared>> objects_;
  std::unique_ptr<TextureBinder> textures_;  // owns the textures the draws sample
  DrawCapture* capture_ = nullptr;
};

// The mesh an object names (shape, or an OBJ file); throws MeshError for a bad OBJ.
Mesh makeSceneMesh(const MeshSpec& spec);

}  // namespace pipette::pipeline
