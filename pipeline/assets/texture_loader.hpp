// Textures for `pipette render`: an image file (PNG 8/16-bit or JPEG) or a procedural image
// laid out for the sampler that reads it (2D, 1D, 3D and arrays as stacked layers, cube maps
// as a strip of six faces), decoded from sRGB on request, with box-filtered mipmaps.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "pipeline/texture.hpp"

namespace pipette::pipeline {

// What a sampler declaration asks for (from the shader's reflection).
struct SamplerKind {
  interp::ImageDim dim = interp::ImageDim::Dim2D;
  bool arrayed = false;
  bool shadow = false;                       // sampler2DShadow & co.: depth from the red channel
  TexelFormat format = TexelFormat::Float;   // isampler / usampler: the raw channel values
};

// Sampler state chosen on the command line or in a scene file. Defaults: trilinear, repeat.
struct TextureOptions {
  TextureFilter minFilter = TextureFilter::LinearMipmapLinear;
  TextureFilter magFilter = TextureFilter::Linear;
  TextureWrap wrap = TextureWrap::Repeat;
  glm::vec4 borderColor{0.0f};
  bool srgb = false;  // the file holds sRGB-encoded colour: decode RGB to linear when loading
};

// "nearest", "linear" (no mipmaps), "trilinear" or "mipmap" (= linear_mipmap_linear), or a GL
// name "nearest_mipmap_nearest" ... "linear_mipmap_linear": {min, mag}.
std::optional<std::pair<TextureFilter, TextureFilter>> parseTextureFilter(std::string_view name);
// "repeat", "mirrored_repeat" ("mirror"), "clamp_to_edge" ("clamp"), "clamp_to_border" ("border").
std::optional<TextureWrap> parseTextureWrap(std::string_view name);
extern const char* const kTextureFilterNames;  // for messages: "nearest, linear, trilinear, ..."
extern const char* const kTextureWrapNames;

// The sRGB transfer function inverted (IEC 61966-2-1): c <= 0.04045 ? c / 12.92 :
// ((c + 0.055) / 1.055)^2.4.
float srgbToLinear(float c);

// Box-filtered mip chain below `base` down to 1x1: each texel of level n+1 is the mean of the
// 2x2 (3D: 2x2x2) texels of level n it covers (an odd size's last texel is counted twice).
// dims: 1, 2 or 3 filtered dimensions; array layers and cube faces are kept apart.
std::vector<TextureLevel> generateMipmaps(TextureLevel base, int32_t dims);

// Loads `source` (a file, or a name makeNamedImage knows) as the sampler kind needs it.
// Layouts: 2D as the picture (its bottom row at t = 0); 1D the picture's bottom row; 2D
// arrays and 3D square layers stacked top to bottom (layer 0 on top); 1D arrays one row per
// layer from the top; cube maps a strip of six square faces left to right +X -X +Y -Y +Z -Z,
// each face's top row at t = 0 as GL's cube faces run (cube arrays: strips stacked).
// A generated image becomes a cube strip of six tinted faces, or four tinted layers for 2D
// arrays and 3D textures, so every sampler kind can read one.
// Throws ImageIoError (naming the file) when it cannot be read or has the wrong shape.
std::unique_ptr<Texture> loadTexture(const std::string& source, const SamplerKind& kind, const TextureOptions& options);

}  // namespace pipette::pipeline
