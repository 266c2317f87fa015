// Texture sampling after the GL 4.5 compatibility specification, section 8.14: level of detail
// from the scale factor rho, mipmap level selection, nearest and linear texel filtering with
// wrap modes, depth comparison before filtering, and texel fetches.
#include "pipeline/texture.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace pipette::pipeline {

namespace {

int32_t wrapIndex(TextureWrap wrap, int32_t i, int32_t size, bool* border) {
  switch (wrap) {
    case TextureWrap::Repeat: return ((i % size) + size) % size;
    case TextureWrap::MirroredRepeat: {
      int32_t period = 2 * size;
      int32_t m = ((i % period) + period) % period;
      return m < size ? m : period - 1 - m;
    }
    case TextureWrap::ClampToEdge: return std::clamp(i, 0, size - 1);
    case TextureWrap::ClampToBorder:
      if (i < 0 || i >= size) *border = true;
      return std::clamp(i, 0, size - 1);
  }
  return 0;
}

bool compareDepth(CompareFunc func, float ref, float texel) {
  switch (func) {
    case CompareFunc::Never: return false;
    case CompareFunc::Less: return ref < texel;
    case CompareFunc::Equal: return ref == texel;
    case CompareFunc::LessEqual: return ref <= texel;
    case CompareFunc::Greater: return ref > texel;
    case CompareFunc::NotEqual: return ref != texel;
    case CompareFunc::GreaterEqual: return ref >= texel;
    case CompareFunc::Always: return true;
  }
  return false;
}

bool usesMipmaps(TextureFilter f) { return f != TextureFilter::Nearest && f != TextureFilter::Linear; }
bool isLinear(TextureFilter f) {
  return f == TextureFilter::Linear || f == TextureFilter::LinearMipmapNearest || f == TextureFilter::LinearMipmapLinear;
}

float fractional(float v) { return v - std::floor(v); }

}  // namespace

// Where one lane samples: normalized coordinates (rectangles are normalized here), the
// array layer, the comparison reference and the texel offset.
struct Texture::Lookup {
  std::array<float, 3> coord{};
  int32_t layer = 0;
  bool hasDref = false;
  float dref = 0.0f;
  std::array<int32_t, 3> offset{};
};

Texture::Texture(interp::ImageDim dim, bool arrayed, std::vector<TextureLevel> levels, SamplerState sampler)
    : dim_(dim), arrayed_(arrayed), levels_(std::move(levels)), sampler_(sampler) {}

void Texture::setLevel(int32_t level, TextureLevel image) {
  if (level < 0) return;
  if (size_t(level) >= levels_.size()) levels_.resize(size_t(level) + 1, TextureLevel{0, 0, 0, {}});
  levels_[size_t(level)] = std::move(image);
}

const TextureLevel* Texture::level(int32_t level) const {
  if (level < 0 || size_t(level) >= levels_.size() || levels_[size_t(level)].texels.empty()) return nullptr;
  return &levels_[size_t(level)];
}

int32_t Texture::spatialDims() const {
  switch (dim_) {
    case interp::ImageDim::Dim1D: case interp::ImageDim::Buffer: return 1;
    case interp::ImageDim::Dim3D: case interp::ImageDim::Cube: return 3;
    default: return 2;
  }
}

// q in the specification: the last level a mipmap chain from the base level may use.
int32_t Texture::maxLevel() const {
  const TextureLevel* base = level(sampler_.baseLevel);
  if (!base) return sampler_.baseLevel;
  int32_t largest = std::max(base->width, spatialDims() > 1 && !(arrayed_ && spatialDims() == 1) ? base->height : 1);
  if (dim_ == interp::ImageDim::Dim3D) largest = std::max(largest, base->depth);
  int32_t p = sampler_.baseLevel + static_cast<int32_t>(std::floor(std::log2(float(std::max(largest, 1)))));
  return std::min(p, sampler_.maxLevel);
}

bool Texture::complete() const {
  const TextureLevel* base = level(sampler_.baseLevel);
  if (!base || sampler_.baseLevel > sampler_.maxLevel) return false;
  if (!usesMipmaps(sampler_.minFilter)) return true;
  for (int32_t l = sampler_.baseLevel + 1; l <= maxLevel(); ++l) {
    const TextureLevel* image = level(l);
    int32_t shift = l - sampler_.baseLevel;
    if (!image || image->width != std::max(1, base->width >> shift)) return false;
    if (spatialDims() >= 2 && !arrayed_ && image->height != std::max(1, base->height >> shift)) return false;
  }
  return true;
}

std::array<int32_t, 3> Texture::size(int32_t lod) const {
  const TextureLevel* image = level(sampler_.baseLevel + lod);
  if (!image) return {0, 0, 0};
  switch (dim_) {
    case interp::ImageDim::Dim1D: return {image->width, arrayed_ ? image->depth : 0, 0};
    case interp::ImageDim::Dim3D: return {image->width, image->height, image->depth};
    default: return {image->width, image->height, arrayed_ ? image->depth : 0};
  }
}

glm::vec4 Texture::applyDepthMode(float r) const {
  switch (sampler_.depthMode) {
    case DepthTextureMode::Luminance: return {r, r, r, 1.0f};
    case DepthTextureMode::Intensity: return {r, r, r, r};
    case DepthTextureMode::Alpha: return {0.0f, 0.0f, 0.0f, r};
    case DepthTextureMode::Red: return {r, 0.0f, 0.0f, 1.0f};
  }
  return {r, r, r, 1.0f};
}

glm::vec4 Texture::texelOrBorder(const TextureLevel& image, std::array<int32_t, 3> i, const Lookup& at) const {
  bool border = false;
  const int32_t dims = spatialDims();
  const std::array<int32_t, 3> sizes{image.width, image.height, image.depth};
  for (int32_t c = 0; c < dims; ++c) i[size_t(c)] = wrapIndex(sampler_.wrap[size_t(c)], i[size_t(c)], sizes[size_t(c)], &border);
  if (dims < 2) i[1] = 0;
  if (dims < 3) i[2] = arrayed_ ? std::clamp(at.layer, 0, image.depth - 1) : 0;
  if (dims == 1 && arrayed_) i[1] = 0;
  glm::vec4 v = border ? sampler_.borderColor : glm::vec4(image.texel(i[0], i[1], i[2])[0], image.texel(i[0], i[1], i[2])[1],
                                                          image.texel(i[0], i[1], i[2])[2], image.texel(i[0], i[1], i[2])[3]);
  if (at.hasDref) {
    float ref = std::clamp(at.dref, 0.0f, 1.0f);
    float r = sampler_.compareEnable ? (compareDepth(sampler_.compareFunc, ref, v.x) ? 1.0f : 0.0f) : v.x;
    return {r, r, r, r};
  }
  return v;
}

// Nearest: the texel containing u = s * size; linear: the 2^n texels around u - 1/2, weighted.
glm::vec4 Texture::filterLevel(int32_t levelIndex, bool linear, const Lookup& at) const {
  const TextureLevel* image = level(levelIndex);
  if (!image) return {0.0f, 0.0f, 0.0f, 1.0f};
  const int32_t dims = spatialDims();
  const std::array<int32_t, 3> sizes{image->width, image->height, image->depth};
  std::array<int32_t, 3> base{};
  std::array<float, 3> weight{};
  for (int32_t c = 0; c < dims; ++c) {
    float u = at.coord[size_t(c)] * float(sizes[size_t(c)]);
    if (linear) u -= 0.5f;
    base[size_t(c)] = static_cast<int32_t>(std::floor(u)) + at.offset[size_t(c)];
    weight[size_t(c)] = linear ? fractional(u) : 0.0f;
  }
  if (!linear) return texelOrBorder(*image, base, at);
  glm::vec4 sum(0.0f);
  for (int32_t corner = 0; corner < (1 << dims); ++corner) {
    std::array<int32_t, 3> i = base;
    float w = 1.0f;
    for (int32_t c = 0; c < dims; ++c) {
      bool upper = (corner >> c) & 1;
      i[size_t(c)] += upper ? 1 : 0;
      w *= upper ? weight[size_t(c)] : 1.0f - weight[size_t(c)];
    }
    if (w != 0.0f) sum += w * texelOrBorder(*image, i, at);
  }
  return sum;
}

// lambda = log2(rho) + biases, rho the larger of the two screen-axis scale factors.
float Texture::lambda(const interp::SampleRequest& req, uint32_t lane, int32_t baseLevel) const {
  float lod = 0.0f;
  if (req.explicitLod) {
    lod = req.lod[lane];
  } else if (req.hasGrad) {
    const TextureLevel* image = level(baseLevel);
    const std::array<float, 3> sizes{float(image->width), float(image->height), float(image->depth)};
    const bool rect = dim_ == interp::ImageDim::Rect;
    float x2 = 0.0f, y2 = 0.0f;
    for (int32_t c = 0; c < spatialDims(); ++c) {
      float scale = rect ? 1.0f : sizes[size_t(c)];
      x2 += (req.ddx[size_t(c)][lane] * scale) * (req.ddx[size_t(c)][lane] * scale);
      y2 += (req.ddy[size_t(c)][lane] * scale) * (req.ddy[size_t(c)][lane] * scale);
    }
    float rho = std::sqrt(std::max(x2, y2));
    lod = rho > 0.0f ? std::log2(rho) : -1000.0f;
  }
  lod += sampler_.lodBias + (req.hasBias ? req.bias[lane] : 0.0f);
  float minLod = req.hasMinLod ? std::max(sampler_.minLod, req.minLod[lane]) : sampler_.minLod;
  return std::clamp(lod, minLod, sampler_.maxLod);
}

glm::vec4 Texture::sampleLane(const interp::SampleRequest& req, uint32_t lane) const {
  Lookup at;
  const TextureLevel* base = level(sampler_.baseLevel);
  const int32_t dims = spatialDims();
  const std::array<float, 3> baseSizes{float(base->width), float(base->height), float(base->depth)};
  for (int32_t c = 0; c < dims && c < int32_t(req.coordCount); ++c)
    at.coord[size_t(c)] = dim_ == interp::ImageDim::Rect ? req.coord[size_t(c)][lane] / baseSizes[size_t(c)]
                                                         : req.coord[size_t(c)][lane];
  if (arrayed_ && int32_t(req.coordCount) > dims)
    at.layer = static_cast<int32_t>(std::floor(req.coord[size_t(dims)][lane] + 0.5f));
  at.hasDref = req.hasDref;
  at.dref = req.dref[lane];
  if (req.hasOffset)
    for (int32_t c = 0; c < dims; ++c) at.offset[size_t(c)] = req.offset[size_t(c)][lane];
  const float l = lambda(req, lane, sampler_.baseLevel);
  const TextureFilter mag = sampler_.magFilter, min = sampler_.minFilter;
  const float c = (mag == TextureFilter::Linear &&
                   (min == TextureFilter::NearestMipmapNearest || min == TextureFilter::NearestMipmapLinear)) ? 0.5f : 0.0f;
  glm::vec4 v;
  if (l <= c || !usesMipmaps(min)) {
    v = filterLevel(sampler_.baseLevel, isLinear(l <= c ? mag : min), at);
  } else if (min == TextureFilter::NearestMipmapNearest || min == TextureFilter::LinearMipmapNearest) {
    int32_t d = l <= 0.5f ? sampler_.baseLevel : sampler_.baseLevel + int32_t(std::ceil(l + 0.5f)) - 1;
    v = filterLevel(std::min(d, maxLevel()), isLinear(min), at);
  } else {
    const int32_t q = maxLevel();
    int32_t d1 = std::min(sampler_.baseLevel + int32_t(std::floor(l)), q);
    int32_t d2 = std::min(d1 + 1, q);
    float f = fractional(l);
    v = (1.0f - f) * filterLevel(d1, isLinear(min), at) + f * filterLevel(d2, isLinear(min), at);
  }
  if (depthFormat_ && !req.hasDref) return applyDepthMode(v.x);
  return v;
}

glm::vec4 Texture::fetchLane(const interp::SampleRequest& req, uint32_t lane) const {
  int32_t lod = req.explicitLod ? std::bit_cast<int32_t>(req.lod[lane]) : 0;
  const TextureLevel* image = level(sampler_.baseLevel + lod);
  if (!image) return glm::vec4(0.0f);
  std::array<int32_t, 3> i{};
  for (uint32_t c = 0; c < req.coordCount && c < 3; ++c) {
    i[c] = std::bit_cast<int32_t>(req.coord[c][lane]);
    if (req.hasOffset) i[c] += req.offset[c][lane];
  }
  if (spatialDims() == 1 && arrayed_) std::swap(i[1], i[2]);
  if (spatialDims() == 2 && !arrayed_) i[2] = 0;
  if (spatialDims() == 1 && !arrayed_) i[1] = i[2] = 0;
  if (i[0] < 0 || i[1] < 0 || i[2] < 0 || i[0] >= image->width || i[1] >= image->height || i[2] >= image->depth)
    return glm::vec4(0.0f);
  const float* t = image->texel(i[0], i[1], i[2]);
  glm::vec4 v(t[0], t[1], t[2], t[3]);
  return depthFormat_ ? applyDepthMode(v.x) : v;
}

void Texture::sample(const interp::SampleRequest& req, interp::SampleResult& out) const {
  const bool ok = complete();
  for (uint32_t l = 0; l < interp::kLanes; ++l) {
    if (!interp::laneIn(req.lanes, l)) continue;
    glm::vec4 v = !ok ? glm::vec4(0.0f, 0.0f, 0.0f, 1.0f) : req.integerCoords ? fetchLane(req, l) : sampleLane(req, l);
    for (int c = 0; c < 4; ++c) out[size_t(c)][l] = std::bit_cast<uint32_t>(v[c]);
  }
}

}  // namespace pipette::pipeline
