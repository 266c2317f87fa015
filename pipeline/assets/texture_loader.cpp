// Image -> texture: decode the file (or make the named image), normalise (or keep integers),
// decode sRGB, cut the picture into the layers the sampler kind needs, build the mip chain.
#include "pipeline/assets/texture_loader.hpp"

#include <algorithm>
#include <cmath>

#include "pipeline/assets/jpeg_reader.hpp"
#include "pipeline/assets/procedural_textures.hpp"

namespace pipette::pipeline {

const char* const kTextureFilterNames =
    "nearest, linear, trilinear (or mipmap), nearest_mipmap_nearest, linear_mipmap_nearest, "
    "nearest_mipmap_linear, linear_mipmap_linear";
const char* const kTextureWrapNames = "repeat, mirrored_repeat (or mirror), clamp_to_edge (or clamp), clamp_to_border (or border)";

std::optional<std::pair<TextureFilter, TextureFilter>> parseTextureFilter(std::string_view n) {
  using F = TextureFilter;
  if (n == "nearest") return std::pair{F::Nearest, F::Nearest};
  if (n == "linear" || n == "bilinear") return std::pair{F::Linear, F::Linear};
  if (n == "trilinear" || n == "mipmap" || n == "linear_mipmap_linear") return std::pair{F::LinearMipmapLinear, F::Linear};
  if (n == "nearest_mipmap_nearest") return std::pair{F::NearestMipmapNearest, F::Nearest};
  if (n == "linear_mipmap_nearest") return std::pair{F::LinearMipmapNearest, F::Linear};
  if (n == "nearest_mipmap_linear") return std::pair{F::NearestMipmapLinear, F::Nearest};
  return std::nullopt;
}

std::optional<TextureWrap> parseTextureWrap(std::string_view n) {
  if (n == "repeat") return TextureWrap::Repeat;
  if (n == "mirrored_repeat" || n == "mirror") return TextureWrap::MirroredRepeat;
  if (n == "clamp_to_edge" || n == "clamp") return TextureWrap::ClampToEdge;
  if (n == "clamp_to_border" || n == "border") return TextureWrap::ClampToBorder;
  return std::nullopt;
}

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

namespace {

// The next level down: halve each filtered dimension (never below 1) and average the texels
// each new texel covers.
TextureLevel downsample(const TextureLevel& src, int32_t dims) {
  TextureLevel dst;
  dst.width = std::max(1, src.width / 2);
  dst.height = dims >= 2 ? std::max(1, src.height / 2) : src.height;
  dst.depth = dims == 3 ? std::max(1, src.depth / 2) : src.depth;
  dst.texels.assign(size_t(dst.width) * dst.height * dst.depth * 4, 0.0f);
  const int32_t fx = src.width > 1 ? 2 : 1, fy = dims >= 2 && src.height > 1 ? 2 : 1, fz = dims == 3 && src.depth > 1 ? 2 : 1;
  const float weight = 1.0f / float(fx * fy * fz);
  for (int32_t z = 0; z < dst.depth; ++z)
    for (int32_t y = 0; y < dst.height; ++y)
      for (int32_t x = 0; x < dst.width; ++x) {
        float* out = dst.texels.data() + ((size_t(z) * dst.height + y) * dst.width + x) * 4;
        for (int32_t k = 0; k < fz; ++k)
          for (int32_t j = 0; j < fy; ++j)
            for (int32_t i = 0; i < fx; ++i) {
              const float* t = src.texel(std::min(x * fx + i, src.width - 1), std::min(y * fy + j, src.height - 1),
                                         std::min(z * fz + k, src.depth - 1));
              for (int c = 0; c < 4; ++c) out[c] += weight * t[c];
            }
      }
  return dst;
}

// A decoded picture, top row first, 4 floats a pixel.
struct Picture {
  int32_t width = 0, height = 0;
  std::vector<float> rgba;
  const float* at(int32_t x, int32_t row) const { return rgba.data() + (size_t(row) * width + x) * 4; }
};

// A generated image repeated into the layout the kind needs: a cube strip of six faces, each
// tinted by its own colour (+X red, -X cyan, +Y green, -Y magenta, +Z blue, -Z yellow: which
// face is which shows in the picture), or four layers (2D arrays, 3D) tinted red, green, blue
// and white.
Picture namedPicture(const TextureLevel& image, const SamplerKind& kind) {
  const glm::vec4 kFaces[6] = {{1, 0.25f, 0.25f, 1}, {0.25f, 1, 1, 1}, {0.25f, 1, 0.25f, 1},
                               {1, 0.25f, 1, 1},     {0.25f, 0.25f, 1, 1}, {1, 1, 0.25f, 1}};
  const glm::vec4 kLayers[4] = {{1, 0.25f, 0.25f, 1}, {0.25f, 1, 0.25f, 1}, {0.25f, 0.25f, 1, 1}, {1, 1, 1, 1}};
  const bool cube = kind.dim == interp::ImageDim::Cube;
  const bool stacked = !cube && kind.dim != interp::ImageDim::Dim1D && (kind.arrayed || kind.dim == interp::ImageDim::Dim3D);
  const int32_t across = cube ? 6 : 1, down = stacked ? 4 : 1;
  Picture p;
  p.width = image.width * across, p.height = image.height * down;
  p.rgba.resize(size_t(p.width) * p.height * 4);
  for (int32_t row = 0; row < p.height; ++row)
    for (int32_t x = 0; x < p.width; ++x) {
      const float* t = image.texel(x % image.width, image.height - 1 - row % image.height, 0);  // GL order -> picture
      const glm::vec4 tint = cube ? kFaces[x / image.width] : stacked ? kLayers[row / image.height] : glm::vec4(1.0f);
      float* out = p.rgba.data() + (size_t(row) * p.width + x) * 4;
      for (int c = 0; c < 4; ++c) out[c] = kind.format != TexelFormat::Float ? std::round(t[c] * 255.0f) : t[c] * tint[c];
    }
  return p;
}

Picture readPicture(const std::string& source, const SamplerKind& kind, const TextureOptions& options) {
  if (std::optional<TextureLevel> named = makeNamedImage(source)) return namedPicture(*named, kind);
  Picture p;
  PngImage image = readImageFile(source);
  p.width = int32_t(image.width), p.height = int32_t(image.height);
  p.rgba.resize(image.channels.size());
  const bool decodeSrgb = options.srgb && kind.format == TexelFormat::Float && !kind.shadow;
  for (size_t i = 0; i < image.channels.size(); ++i) {
    float v = float(image.channels[i]);
    if (kind.format == TexelFormat::Float) v /= float(image.maxValue());
    p.rgba[i] = decodeSrgb && i % 4 != 3 ? srgbToLinear(v) : v;
  }
  return p;
}

// Copies a w x h block of the picture at (x0, row0) into layer z of `level`; flipped puts the
// block's bottom row at t = 0.
void copyBlock(const Picture& p, int32_t x0, int32_t row0, bool flipped, TextureLevel& level, int32_t z) {
  for (int32_t y = 0; y < level.height; ++y) {
    const int32_t row = row0 + (flipped ? level.height - 1 - y : y);
    for (int32_t x = 0; x < level.width; ++x) {
      const float* src = p.at(x0 + x, row);
      float* dst = level.texels.data() + ((size_t(z) * level.height + y) * level.width + x) * 4;
      std::copy(src, src + 4, dst);
    }
  }
}

[[noreturn]] void wrongShape(const std::string& source, const Picture& p, const std::string& need) {
  throw ImageIoError(source + ": a " + std::to_string(p.width) + "x" + std::to_string(p.height) + " image cannot be " + need);
}

// The base level in the layout the sampler kind reads (see loadTexture).
TextureLevel layOut(const std::string& source, const Picture& p, const SamplerKind& kind) {
  using interp::ImageDim;
  TextureLevel level;
  auto allocate = [&](int32_t w, int32_t h, int32_t d) {
    level = TextureLevel{w, h, d, std::vector<float>(size_t(w) * h * d * 4, 0.0f)};
  };
  if (kind.dim == ImageDim::Cube) {
    const int32_t face = p.width / 6;
    if (face < 1 || p.width != 6 * face || p.height % face) wrongShape(source, p, "a cube map: give a strip of six square faces (width = 6 x height)");
    const int32_t layers = kind.arrayed ? p.height / face : 1;
    allocate(face, face, 6 * layers);
    for (int32_t z = 0; z < 6 * layers; ++z) copyBlock(p, (z % 6) * face, (z / 6) * face, false, level, z);
  } else if (kind.dim == ImageDim::Dim1D && kind.arrayed) {
    allocate(p.width, 1, p.height);
    for (int32_t z = 0; z < p.height; ++z) copyBlock(p, 0, z, false, level, z);
  } else if (kind.dim == ImageDim::Dim1D) {
    allocate(p.width, 1, 1);
    copyBlock(p, 0, p.height - 1, false, level, 0);
  } else if (kind.arrayed || kind.dim == ImageDim::Dim3D) {
    if (p.height % p.width) wrongShape(source, p, std::string("a ") + (kind.arrayed ? "2D array" : "3D texture") +
                                                      ": stack square layers top to bottom (height = layers x width)");
    allocate(p.width, p.width, p.height / p.width);
    for (int32_t z = 0; z < level.depth; ++z) copyBlock(p, 0, z * p.width, true, level, z);
  } else {
    allocate(p.width, p.height, 1);
    copyBlock(p, 0, 0, true, level, 0);
  }
  return level;
}

int32_t filteredDims(interp::ImageDim dim) {
  return dim == interp::ImageDim::Dim1D ? 1 : dim == interp::ImageDim::Dim3D ? 3 : 2;
}

}  // namespace

std::vector<TextureLevel> generateMipmaps(TextureLevel base, int32_t dims) {
  std::vector<TextureLevel> levels{std::move(base)};
  while (true) {
    const TextureLevel& last = levels.back();
    if (last.width == 1 && (dims < 2 || last.height == 1) && (dims < 3 || last.depth == 1)) break;
    levels.push_back(downsample(last, dims));
  }
  return levels;
}

std::unique_ptr<Texture> loadTexture(const std::string& source, const SamplerKind& kind, const TextureOptions& options) {
  SamplerState s;
  s.minFilter = options.minFilter;
  s.magFilter = options.magFilter;
  s.wrap = {options.wrap, options.wrap, options.wrap};
  s.borderColor = options.borderColor;
  const bool rect = kind.dim == interp::ImageDim::Rect;
  if (kind.format != TexelFormat::Float || rect) {
    // Integer textures cannot filter (GL makes them incomplete) and rectangles have no
    // mipmaps: keep the choice of nearest vs linear where it is allowed.
    bool mip = s.minFilter != TextureFilter::Nearest && s.minFilter != TextureFilter::Linear;
    if (kind.format != TexelFormat::Float) s.magFilter = TextureFilter::Nearest, s.minFilter = mip && !rect ? TextureFilter::NearestMipmapNearest : TextureFilter::Nearest;
    else s.minFilter = s.magFilter;
  }
  if (kind.shadow) s.compareEnable = true, s.compareFunc = CompareFunc::LessEqual;
  TextureLevel base = layOut(source, readPicture(source, kind, options), kind);
  const bool mipmapped = s.minFilter != TextureFilter::Nearest && s.minFilter != TextureFilter::Linear;
  std::vector<TextureLevel> levels = mipmapped ? generateMipmaps(std::move(base), filteredDims(kind.dim))
                                               : std::vector<TextureLevel>{std::move(base)};
  auto texture = std::make_unique<Texture>(kind.dim, kind.arrayed, std::move(levels), s);
  texture->setFormat(kind.format);
  texture->setDepthFormat(kind.shadow);
  return texture;
}

}  // namespace pipette::pipeline
