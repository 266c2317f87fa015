// The scenes pipette-bench renders with Pipette and with llvmpipe: the reference sphere with
// the lecture's shading models (flat, gouraud, phong), and the full-screen scenes of the kinds
// students write (issue #13): an SDF raymarcher, fbm noise, 16 point lights, and a textured
// floor (mipmapped, trilinear, normal-mapped). Both renderers get the same mesh, uniforms and
// texels.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "bench/llvmpipe_renderer.hpp"
#include "pipeline/assets/mesh.hpp"
#include "pipeline/texture.hpp"

namespace pipette::bench {

// A 2D texture bound to the sampler uniform `sampler`: its whole mip chain, RGBA8 values
// (k / 255) as floats, sampled trilinearly with repeat.
struct BenchTexture {
  std::string sampler;
  std::vector<pipeline::TextureLevel> levels;
};

struct Scene {
  pipeline::Mesh mesh;
  std::string vertexPath, fragmentPath;  // under the source tree's shaders/
  std::string vertexSource, fragmentSource;
  std::vector<GlUniform> uniforms;
  std::vector<BenchTexture> textures;
};

bool isSphereScene(const std::string& name);  // flat, gouraud, phong
bool isShaderScene(const std::string& name);  // raymarch, fbm, lights, textured
extern const std::vector<std::string> kSphereScenes, kShaderScenes;

// `tris`: the sphere's triangle count (ignored by the shader scenes).
Scene makeScene(const std::string& name, uint32_t tris, uint32_t width, uint32_t height);

}  // namespace pipette::bench
