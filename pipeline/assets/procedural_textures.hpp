// Texture images made from a formula rather than a file: piglit's (rgbw quadrants, the
// checkerboard) shared by the shader-test runner and `pipette render`, and a UV gradient.
// Levels are GL-ordered: row 0 is t = 0, the bottom of the picture.
#pragma once
#include <optional>
#include <string>

#include <glm/vec4.hpp>

#include "pipeline/texture.hpp"

namespace pipette::pipeline {

// piglit_rgbw_image: red bottom-left, green bottom-right, blue top-left, white top-right.
// `quantize` rounds to n/255 as an RGBA8 texture stores it.
TextureLevel makeRgbwImage(int32_t width, int32_t height, bool quantize = true);
// piglit_checkerboard_texture: tiles of tileWidth x tileHeight texels, `black` in the
// bottom-left tile and alternating from there.
TextureLevel makeCheckerboardImage(int32_t width, int32_t height, int32_t tileWidth, int32_t tileHeight,
                                   const glm::vec4& black, const glm::vec4& white, bool quantize = true);
// r = s, g = t at texel centres, b = 0: which way a texture runs across a mesh.
TextureLevel makeUvGradientImage(int32_t width, int32_t height);

// The names `pipette render` accepts in place of an image file: "checkerboard" (64x64, 8x8
// tiles), "rgbw" (64x64), "uv" (64x64). nullopt for any other name.
std::optional<TextureLevel> makeNamedImage(const std::string& name);
bool isNamedImage(const std::string& name);

}  // namespace pipette::pipeline
