// Textures as the interpreter samples them: a mip chain of RGBA texels (1D, 2D, 3D, cube,
// rectangle, 1D/2D/cube arrays; float or integer formats) with GL sampler state —
// nearest/linear filtering, mipmap selection from the LOD, wrap modes, border colour, depth
// comparison and depth texture mode, cube-map face selection, textureGather and textureQueryLod.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include "interpreter/image_interface.hpp"
#include "pipeline/state.hpp"

namespace pipette::pipeline {

enum class TextureFilter : uint8_t {
  Nearest,
  Linear,
  NearestMipmapNearest,
  LinearMipmapNearest,
  NearestMipmapLinear,
  LinearMipmapLinear,
};

enum class TextureWrap : uint8_t { Repeat, MirroredRepeat, ClampToEdge, ClampToBorder };

// What the texels are: normalized/float formats sample as floats; integer formats (isampler,
// usampler) hold whole numbers (exact up to 2^24) and return int or uint bits.
enum class TexelFormat : uint8_t { Float, Int, Uint };

// GL_DEPTH_TEXTURE_MODE (compatibility profile): how a depth value r becomes RGBA.
enum class DepthTextureMode : uint8_t { Luminance, Intensity, Alpha, Red };

// glTexParameter state. Defaults are GL's.
struct SamplerState {
  TextureFilter minFilter = TextureFilter::NearestMipmapLinear;
  TextureFilter magFilter = TextureFilter::Linear;
  std::array<TextureWrap, 3> wrap{TextureWrap::Repeat, TextureWrap::Repeat, TextureWrap::Repeat};
  glm::vec4 borderColor{0.0f};
  float lodBias = 0.0f;
  float minLod = -1000.0f, maxLod = 1000.0f;
  int32_t baseLevel = 0, maxLevel = 1000;
  bool compareEnable = false;                 // GL_COMPARE_REF_TO_TEXTURE
  CompareFunc compareFunc = CompareFunc::LessEqual;
  DepthTextureMode depthMode = DepthTextureMode::Luminance;
};

// One mip level: width x height x depth texels (depth = layers for arrays; 6 faces a layer
// for cube maps, in GL's order +X -X +Y -Y +Z -Z), 4 floats each, row by row from t = 0
// (the bottom of a GL image).
struct TextureLevel {
  int32_t width = 1, height = 1, depth = 1;
  std::vector<float> texels;
  const float* texel(int32_t x, int32_t y, int32_t z) const {
    return texels.data() + ((size_t(z) * height + y) * width + x) * 4;
  }
};

class Texture : public interp::SampledImage {
 public:
  Texture(interp::ImageDim dim, bool arrayed, std::vector<TextureLevel> levels, SamplerState sampler = {});

  interp::ImageDim dim() const override { return dim_; }
  bool arrayed() const override { return arrayed_; }
  void sample(const interp::SampleRequest& req, interp::SampleResult& out) const override;
  void queryLod(const interp::SampleRequest& req, interp::SampleResult& out) const override;
  std::array<int32_t, 3> size(int32_t level) const override;
  int32_t levels() const override { return static_cast<int32_t>(levels_.size()); }

  SamplerState& sampler() { return sampler_; }
  const SamplerState& sampler() const { return sampler_; }
  // Sets level `level`, growing the chain with empty levels as needed.
  void setLevel(int32_t level, TextureLevel image);
  const TextureLevel* level(int32_t level) const;

  // Depth formats sample as DepthTextureMode of r unless compared (a Dref lookup).
  void setDepthFormat(bool depth) { depthFormat_ = depth; }
  bool depthFormat() const { return depthFormat_; }
  void setFormat(TexelFormat format) { format_ = format; }
  TexelFormat format() const { return format_; }

  // GL texture completeness (3.8.14): an incomplete texture samples as (0, 0, 0, 1).
  bool complete() const;

 private:
  struct Lookup;
  Lookup lookupFor(const interp::SampleRequest& req, uint32_t lane) const;
  glm::vec4 sampleLane(const interp::SampleRequest& req, uint32_t lane) const;
  glm::vec4 fetchLane(const interp::SampleRequest& req, uint32_t lane) const;
  float unclampedLambda(const interp::SampleRequest& req, uint32_t lane, const Lookup& at) const;
  float lambda(const interp::SampleRequest& req, uint32_t lane, const Lookup& at) const;
  glm::vec4 filterLevel(int32_t level, bool linear, const Lookup& at) const;
  glm::vec4 gatherLevel(int32_t level, int32_t component, const Lookup& at) const;
  glm::vec4 texelOrBorder(const TextureLevel& image, std::array<int32_t, 3> i, const Lookup& at) const;
  glm::vec4 applyDepthMode(float r) const;
  int32_t spatialDims() const;
  int32_t maxLevel() const;

  interp::ImageDim dim_;
  bool arrayed_;
  std::vector<TextureLevel> levels_;
  SamplerState sampler_;
  bool depthFormat_ = false;
  TexelFormat format_ = TexelFormat::Float;
};

}  // namespace pipette::pipeline
