// A tiny hand-drawn 5x7 bitmap font for labelling images (the demo's panels, the overdraw
// legend): capital letters, digits and a little punctuation, drawn into a colour target at an
// integer scale. Lower-case letters are drawn as capitals; unknown characters as a box.
#pragma once
#include <cstdint>
#include <string_view>

#include <glm/vec4.hpp>

#include "pipeline/framebuffer.hpp"

namespace pipette::pipeline {

constexpr uint32_t kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;  // in font pixels

// Width and height in image pixels of `text` drawn at `scale`.
uint32_t labelWidth(std::string_view text, uint32_t scale);
uint32_t labelHeight(uint32_t scale);

// Draws `text` with its top-left corner at column x, `rowFromTop` rows below the top of the
// image (labels are placed the way one reads a picture, not in GL's bottom-up rows). A
// one-pixel dark shadow keeps it readable on any background. Pixels outside are clipped.
void drawLabel(ColorTarget& target, int32_t x, int32_t rowFromTop, std::string_view text, uint32_t scale,
               const glm::vec4& color, bool shadow = true);

}  // namespace pipette::pipeline
