// What `pipette render` draws, as plain data: output size and background, a camera, lights,
// and objects (mesh + shaders + transform + uniforms + draw state). The command line, the
// built-in demo and scene files all build one of these; SceneRenderer draws it.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "pipeline/state.hpp"
#include "pipeline/assets/texture_loader.hpp"

namespace pipette::pipeline {

// A look-at camera with a symmetric perspective frustum (gluLookAt + gluPerspective).
struct Camera {
  glm::vec3 position{0.0f, 0.0f, 3.2f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovYDegrees = 45.0f;  // vertical field of view
  float nearPlane = 0.1f;
  float farPlane = 100.0f;

  // World -> view space: the camera at the origin looking down -z, `up` projected to +y.
  glm::mat4 viewMatrix() const;
  // View -> clip space, OpenGL convention (ndc z in [-1, 1], -near maps to -1).
  glm::mat4 projectionMatrix(float aspect) const;
};

enum class LightKind : uint8_t { Directional, Point };

// Light in world space. A directional light is at infinity in `direction` (pointing TOWARD
// the light, as N.L wants it); a point light sits at `position`.
struct Light {
  LightKind kind = LightKind::Directional;
  glm::vec3 direction{-0.45f, 0.55f, 0.70f};
  glm::vec3 position{0.0f};
  glm::vec3 color{1.0f};
};

// A uniform value written by the user (scene file or --set): numbers as typed. Integers
// are kept apart so an int uniform can refuse 0.5; booleans are 0/1 integers.
struct UniformSetting {
  std::string name;
  std::vector<double> values;
  bool allIntegers = true;
  // Where it was written, for messages: a scene file's line and column, or (no file) the
  // command-line argument as typed ("--set uTint=1,0").
  std::string file;
  int line = 0, column = 0;
  std::string argument;
};

// A shader given by path (read from disk) or by text (built-in shaders; `path` then only
// names it in diagnostics).
struct ShaderRef {
  std::string path;
  std::optional<std::string> text;
  bool empty() const { return path.empty() && !text; }
};

// An image bound to a sampler by name (--texture, a positional image, or a scene file's
// [textures] / [objects.textures]). `sampler` may name an array element ("uTex[1]").
struct TextureSpec {
  std::string sampler;
  std::string source;       // an image file (PNG or JPEG), or "checkerboard", "rgbw", "uv"
  TextureOptions options;
  bool positional = false;  // glslViewer's u_tex0.. / Shadertoy's iChannel0..: no warning when undeclared
  // Where it was written, for messages, as UniformSetting.
  std::string file;
  int line = 0, column = 0;
  std::string argument;
};

// Model matrix = translate * rotateZ * rotateY * rotateX * scale (rotations in degrees, so
// a point is scaled, then rotated about x, y, z in that order, then moved).
struct Transform {
  glm::vec3 translate{0.0f};
  glm::vec3 rotateDegrees{0.0f};
  glm::vec3 scale{1.0f};
  glm::mat4 matrix() const;
};

// Which mesh: "sphere", "cube", "torus", "plane", "fullscreen" (a clip-space quad for
// fragment-only shaders: no camera, and a generated vertex shader when none is given), or
// "obj" with objPath.
struct MeshSpec {
  std::string shape = "sphere";
  std::string objPath;
  uint32_t detail = 0;  // sphere stacks / torus rings / plane cells; 0 = the default
  bool fit = true;      // obj: centre the model and scale it to radius 1 (models come in any unit)
};

struct SceneObject {
  std::string name;
  MeshSpec mesh;
  ShaderRef vertex, fragment;
  Transform transform;
  // Replaces every vertex colour (and feeds uObjectColor & co.); nullopt keeps the mesh's.
  std::optional<glm::vec3> color = glm::vec3(0.85f, 0.45f, 0.20f);
  float shininess = 32.0f;
  std::vector<UniformSetting> uniforms;  // after the built-in values, before --set
  std::vector<TextureSpec> textures;     // after the scene's, before the command line's
  DepthState depth{true, CompareFunc::Less, true, 1.0f};
  RasterState raster;
  BlendState blend;
  // Pixels, GL convention (x, y of the bottom-left corner); nullopt = the whole image.
  std::optional<Viewport> viewport;
  std::string label;   // drawn at the top-left of the viewport (the demo's FLAT, GOURAUD, PHONG)
  std::string file;    // where it was defined (scene file and line), for messages
  int line = 0;
};

struct Scene {
  std::string path;  // the scene file, or empty
  uint32_t width = 800, height = 600;
  glm::vec4 background{0.12f, 0.13f, 0.16f, 1.0f};
  Camera camera;
  std::vector<Light> lights{Light{}};
  glm::vec3 ambient{0.12f};
  float time = 0.0f;
  int32_t frame = 0;
  std::optional<glm::vec2> mouse;  // pixels from the bottom-left; nullopt = image centre
  std::vector<UniformSetting> uniforms;  // every object, before the object's own
  std::vector<TextureSpec> textures;     // every object; an object's own win
  std::vector<SceneObject> objects;
};

}  // namespace pipette::pipeline
