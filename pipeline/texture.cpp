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

// Cube-map face selection, GL 4.6 table 8.19: the major axis (the direction's largest
// component) picks the face; sc and tc are the two other components, signed so that each
// face's (s, t) = ((sc / |ma| + 1) / 2, (tc / |ma| + 1) / 2) runs as the face image does.
//   face  major   sc    tc          face  major   sc    tc
//   +X    +rx    -rz   -ry          -X    -rx    +rz   -ry
//   +Y    +ry    +rx   +rz          -Y    -ry    +rx   -rz
//   +Z    +rz    +rx   -ry          -Z    -rz    -rx   -ry
struct CubeFaceAxes {
  int32_t sAxis; float sSign;
  int32_t tAxis; float tSign;
  int32_t majorAxis;
};
constexpr CubeFaceAxes kCubeFaces[6] = {
    {2, -1.0f, 1, -1.0f, 0}, {2, 1.0f, 1, -1.0f, 0}, {0, 1.0f, 2, 1.0f, 1},
    {0, 1.0f, 2, -1.0f, 1}, {0, 1.0f, 1, -1.0f, 2}, {0, -1.0f, 1, -1.0f, 2},
};

// Ties go to x, then y (as Mesa's samplers break them).
int32_t cubeFace(const std::array<float, 3>& r) {
  const float ax = std::fabs(r[0]), ay = std::fabs(r[1]), az = std::fabs(r[2]);
  if (ax >= ay && ax >= az) return r[0] >= 0.0f ? 0 : 1;
  if (ay >= az) return r[1] >= 0.0f ? 2 : 3;
  return r[2] >= 0.0f ? 4 : 5;
}

}  // namespace

// Where one lane samples: normalized coordinates (rectangles are normalized here, cube
// directions projected onto their face), the layer (array layer; for cubes 6 * layer + face),
// the comparison reference, the texel offset, and the coordinate derivatives in the same
// normalized space (for the level of detail).
struct Texture::Lookup {
  std::array<float, 3> coord{};
  int32_t layer = 0;
  bool hasDref = false;
  float dref = 0.0f;
  std::array<int32_t, 3> offset{};
  bool hasGrad = false;
  std::array<float, 3> ddx{}, ddy{};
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

// The dimensions filtering walks: a cube face is a 2D image.
int32_t Texture::spatialDims() const {
  switch (dim_) {
    case interp::ImageDim::Dim1D: case interp::ImageDim::Buffer: return 1;
    case interp::ImageDim::Dim3D: return 3;
    default: return 2;
  }
}

// q in the specification: the last level a mipmap chain from the base level may use.
int32_t Texture::maxLevel() const {
  const TextureLevel* base = level(sampler_.baseLevel);
  if (!base) return sampler_.baseLevel;
  int32_t largest = std::max(base->width, spatialDims() > 1 ? base->height : 1);
  if (dim_ == interp::ImageDim::Dim3D) largest = std::max(largest, base->depth);
  int32_t p = sampler_.baseLevel + static_cast<int32_t>(std::floor(std::log2(float(std::max(largest, 1)))));
  return std::min(p, sampler_.maxLevel);
}

// GL 8.17: mipmaps must halve every dimension down the chain; integer formats must not filter.
bool Texture::complete() const {
  const TextureLevel* base = level(sampler_.baseLevel);
  if (!base || sampler_.baseLevel > sampler_.maxLevel) return false;
  if (format_ != TexelFormat::Float &&
      (isLinear(sampler_.magFilter) || isLinear(sampler_.minFilter) || sampler_.minFilter == TextureFilter::NearestMipmapLinear))
    return false;
  if (dim_ == interp::ImageDim::Cube && (base->width != base->height || base->depth % 6 != 0)) return false;
  if (!usesMipmaps(sampler_.minFilter)) return true;
  for (int32_t l = sampler_.baseLevel + 1; l <= maxLevel(); ++l) {
    const TextureLevel* image = level(l);
    int32_t shift = l - sampler_.baseLevel;
    if (!image || image->width != std::max(1, base->width >> shift)) return false;
    if (spatialDims() >= 2 && image->height != std::max(1, base->height >> shift)) return false;
    if (dim_ == interp::ImageDim::Dim3D && image->depth != std::max(1, base->depth >> shift)) return false;
  }
  return true;
}

std::array<int32_t, 3> Texture::size(int32_t lod) const {
  const TextureLevel* image = level(sampler_.baseLevel + lod);
  if (!image) return {0, 0, 0};
  switch (dim_) {
    case interp::ImageDim::Dim1D: return {image->width, arrayed_ ? image->depth : 0, 0};
    case interp::ImageDim::Dim3D: return {image->width, image->height, image->depth};
    case interp::ImageDim::Cube: return {image->width, image->height, arrayed_ ? image->depth / 6 : 0};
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

// One texel after wrapping (a cube face clamps to its edge: seamless filtering across faces
// is not done), or the border colour; compared with the reference for shadow lookups.
glm::vec4 Texture::texelOrBorder(const TextureLevel& image, std::array<int32_t, 3> i, const Lookup& at) const {
  bool border = false;
  const int32_t dims = spatialDims();
  const bool cube = dim_ == interp::ImageDim::Cube;
  const std::array<int32_t, 3> sizes{image.width, image.height, image.depth};
  for (int32_t c = 0; c < dims; ++c) {
    TextureWrap wrap = cube ? TextureWrap::ClampToEdge : sampler_.wrap[size_t(c)];
    i[size_t(c)] = wrapIndex(wrap, i[size_t(c)], sizes[size_t(c)], &border);
  }
  if (dims < 2) i[1] = 0;
  if (dims < 3) i[2] = arrayed_ || cube ? std::clamp(at.layer, 0, image.depth - 1) : 0;
  glm::vec4 v = sampler_.borderColor;
  if (!border) {
    const float* t = image.texel(i[0], i[1], i[2]);
    v = glm::vec4(t[0], t[1], t[2], t[3]);
  }
  if (at.hasDref) {
    float ref = std::clamp(at.dref, 0.0f, 1.0f);
    float r = sampler_.compareEnable ? (compareDepth(sampler_.compareFunc, ref, v.x) ? 1.0f : 0.0f) : v.x;
    return {r, r, r, r};
  }
  return v;
}

// Nearest: the texel containing u = s * size; linear: the 2^n texels around u - 1/2, weighted
// by the fractional parts (bilinear in 2D, trilinear in 3D).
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

// textureGather: one component of the four texels linear filtering would weigh, in GL's
// order (i0, j1), (i1, j1), (i1, j0), (i0, j0); shadow gathers return the four comparisons.
glm::vec4 Texture::gatherLevel(int32_t levelIndex, int32_t component, const Lookup& at) const {
  const TextureLevel* image = level(levelIndex);
  if (!image) return {0.0f, 0.0f, 0.0f, 0.0f};
  const std::array<int32_t, 2> sizes{image->width, image->height};
  std::array<int32_t, 2> base{};
  for (size_t c = 0; c < 2; ++c)
    base[c] = static_cast<int32_t>(std::floor(at.coord[c] * float(sizes[c]) - 0.5f)) + at.offset[c];
  const std::array<int32_t, 2> corners[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  glm::vec4 out;
  for (int k = 0; k < 4; ++k) {
    glm::vec4 t = texelOrBorder(*image, {base[0] + corners[k][0], base[1] + corners[k][1], 0}, at);
    out[k] = at.hasDref ? t.x : t[std::clamp(component, 0, 3)];
  }
  return out;
}

// lambda_base = log2(rho), rho the larger of the two screen-axis scale factors: the length of
// (ds/dx, dt/dx, dr/dx) and of the same along y, each component measured in texels of the
// base level. One texel per pixel gives 0; two gives 1 (level 1 is then the match).
float Texture::unclampedLambda(const interp::SampleRequest& req, uint32_t lane, const Lookup& at) const {
  if (req.explicitLod) return req.lod[lane];
  if (!at.hasGrad) return 0.0f;
  const TextureLevel* image = level(sampler_.baseLevel);
  const std::array<float, 3> sizes{float(image->width), float(image->height), float(image->depth)};
  float x2 = 0.0f, y2 = 0.0f;
  for (int32_t c = 0; c < spatialDims(); ++c) {
    float dx = at.ddx[size_t(c)] * sizes[size_t(c)], dy = at.ddy[size_t(c)] * sizes[size_t(c)];
    x2 += dx * dx;
    y2 += dy * dy;
  }
  float rho = std::sqrt(std::max(x2, y2));
  return rho > 0.0f ? std::log2(rho) : -1000.0f;
}

// lambda' = lambda_base + sampler bias + shader bias, clamped to [min LOD, max LOD] (the
// shader's minLod operand raises the minimum).
float Texture::lambda(const interp::SampleRequest& req, uint32_t lane, const Lookup& at) const {
  float lod = unclampedLambda(req, lane, at);
  lod += sampler_.lodBias + (req.hasBias ? req.bias[lane] : 0.0f);
  float minLod = req.hasMinLod ? std::max(sampler_.minLod, req.minLod[lane]) : sampler_.minLod;
  return std::clamp(lod, minLod, sampler_.maxLod);
}

Texture::Lookup Texture::lookupFor(const interp::SampleRequest& req, uint32_t lane) const {
  Lookup at;
  const TextureLevel* base = level(sampler_.baseLevel);
  const bool cube = dim_ == interp::ImageDim::Cube;
  const int32_t coords = cube ? 3 : spatialDims();
  const bool rect = dim_ == interp::ImageDim::Rect;
  const std::array<float, 3> scale{rect ? 1.0f / float(base->width) : 1.0f, rect ? 1.0f / float(base->height) : 1.0f, 1.0f};
  for (int32_t c = 0; c < coords && c < int32_t(req.coordCount); ++c) {
    at.coord[size_t(c)] = req.coord[size_t(c)][lane] * scale[size_t(c)];
    at.ddx[size_t(c)] = req.ddx[size_t(c)][lane] * scale[size_t(c)];
    at.ddy[size_t(c)] = req.ddy[size_t(c)][lane] * scale[size_t(c)];
  }
  at.hasGrad = req.hasGrad;
  if (arrayed_ && int32_t(req.coordCount) > coords)  // layer = round(coordinate), clamped later
    at.layer = static_cast<int32_t>(std::floor(req.coord[size_t(coords)][lane] + 0.5f));
  at.hasDref = req.hasDref;
  at.dref = req.dref[lane];
  if (req.hasOffset)
    for (int32_t c = 0; c < spatialDims(); ++c) at.offset[size_t(c)] = req.offset[size_t(c)][lane];
  if (!cube) return at;
  // Project the direction r onto its face: s = (sc / |ma| + 1) / 2, and by the quotient rule
  // ds/dx = (dsc/dx |ma| - sc d|ma|/dx) / (2 ma^2), the same for t and along y.
  const std::array<float, 3> r = at.coord, rx = at.ddx, ry = at.ddy;
  const int32_t face = cubeFace(r);
  const CubeFaceAxes& f = kCubeFaces[face];
  const float ma = std::fabs(r[size_t(f.majorAxis)]), sign = r[size_t(f.majorAxis)] >= 0.0f ? 1.0f : -1.0f;
  const float sc = f.sSign * r[size_t(f.sAxis)], tc = f.tSign * r[size_t(f.tAxis)];
  auto faceDerivative = [&](const std::array<float, 3>& d, float axisSign, int32_t axis, float c) {
    float dma = sign * d[size_t(f.majorAxis)];
    return ma > 0.0f ? (axisSign * d[size_t(axis)] * ma - c * dma) / (2.0f * ma * ma) : 0.0f;
  };
  at.coord = {ma > 0.0f ? 0.5f * (sc / ma + 1.0f) : 0.5f, ma > 0.0f ? 0.5f * (tc / ma + 1.0f) : 0.5f, 0.0f};
  at.ddx = {faceDerivative(rx, f.sSign, f.sAxis, sc), faceDerivative(rx, f.tSign, f.tAxis, tc), 0.0f};
  at.ddy = {faceDerivative(ry, f.sSign, f.sAxis, sc), faceDerivative(ry, f.tSign, f.tAxis, tc), 0.0f};
  at.layer = (arrayed_ ? std::max(at.layer, 0) * 6 : 0) + face;
  return at;
}

// GL 8.14.3: the magnification filter below lambda = c, else the minification filter on one
// level (d = ceil(lambda + 1/2) - 1 for *_MIPMAP_NEAREST) or two blended by frac(lambda)
// (*_MIPMAP_LINEAR: trilinear when the levels are filtered linearly too).
glm::vec4 Texture::sampleLane(const interp::SampleRequest& req, uint32_t lane) const {
  const Lookup at = lookupFor(req, lane);
  const float l = lambda(req, lane, at);
  if (req.gatherComponent >= 0) return gatherLevel(sampler_.baseLevel, req.gatherComponent, at);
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

namespace {

uint32_t texelBits(TexelFormat format, float v) {
  switch (format) {
    case TexelFormat::Int: return std::bit_cast<uint32_t>(static_cast<int32_t>(v));
    case TexelFormat::Uint: return v <= 0.0f ? 0u : static_cast<uint32_t>(v);
    default: return std::bit_cast<uint32_t>(v);
  }
}

}  // namespace

// An incomplete texture samples as (0, 0, 0, 1), in the format's own numbers.
void Texture::sample(const interp::SampleRequest& req, interp::SampleResult& out) const {
  const bool ok = complete();
  const TexelFormat format = req.gatherComponent >= 0 && req.hasDref ? TexelFormat::Float : format_;
  for (uint32_t l = 0; l < interp::kLanes; ++l) {
    if (!interp::laneIn(req.lanes, l)) continue;
    glm::vec4 v = !ok ? glm::vec4(0.0f, 0.0f, 0.0f, 1.0f) : req.integerCoords ? fetchLane(req, l) : sampleLane(req, l);
    for (int c = 0; c < 4; ++c) out[size_t(c)][l] = texelBits(format, v[c]);
  }
}

// textureQueryLod (GLSL 4.00 8.9.1): y is lambda relative to the base level after the
// sampler's LOD bias but before any clamp (ARB_texture_query_lod: "obtained after any LOD bias,
// but prior to clamping"); x is the level that would be read, lambda' clamped to the mip chain
// (0 without mipmaps).
void Texture::queryLod(const interp::SampleRequest& req, interp::SampleResult& out) const {
  for (uint32_t l = 0; l < interp::kLanes; ++l) {
    if (!interp::laneIn(req.lanes, l) || !level(sampler_.baseLevel)) continue;
    const Lookup at = lookupFor(req, l);
    float raw = unclampedLambda(req, l, at) + sampler_.lodBias;
    float accessed = usesMipmaps(sampler_.minFilter)
                         ? std::clamp(lambda(req, l, at), 0.0f, float(maxLevel() - sampler_.baseLevel)) : 0.0f;
    out[0][l] = std::bit_cast<uint32_t>(accessed);
    out[1][l] = std::bit_cast<uint32_t>(raw);
  }
}

}  // namespace pipette::pipeline
