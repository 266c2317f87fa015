// The glyphs, as seven rows of five characters ('#' = ink), and the blitter. Drawing
// happens after rendering, straight into the colour target, so labels never go through the
// pipeline (and never disturb depth or the overdraw counts).
#include "pipeline/scene/label_font.hpp"

#include <algorithm>
#include <cctype>

namespace pipette::pipeline {

namespace {

struct Glyph {
  char c;
  const char* rows[kGlyphHeight];
};

constexpr Glyph kGlyphs[] = {
    {'A', {" ### ", "#   #", "#   #", "#####", "#   #", "#   #", "#   #"}},
    {'B', {"#### ", "#   #", "#   #", "#### ", "#   #", "#   #", "#### "}},
    {'C', {" ### ", "#   #", "#    ", "#    ", "#    ", "#   #", " ### "}},
    {'D', {"#### ", "#   #", "#   #", "#   #", "#   #", "#   #", "#### "}},
    {'E', {"#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#####"}},
    {'F', {"#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#    "}},
    {'G', {" ### ", "#   #", "#    ", "# ###", "#   #", "#   #", " ####"}},
    {'H', {"#   #", "#   #", "#   #", "#####", "#   #", "#   #", "#   #"}},
    {'I', {" ### ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "}},
    {'J', {"  ###", "   # ", "   # ", "   # ", "   # ", "#  # ", " ##  "}},
    {'K', {"#   #", "#  # ", "# #  ", "##   ", "# #  ", "#  # ", "#   #"}},
    {'L', {"#    ", "#    ", "#    ", "#    ", "#    ", "#    ", "#####"}},
    {'M', {"#   #", "## ##", "# # #", "# # #", "#   #", "#   #", "#   #"}},
    {'N', {"#   #", "#   #", "##  #", "# # #", "#  ##", "#   #", "#   #"}},
    {'O', {" ### ", "#   #", "#   #", "#   #", "#   #", "#   #", " ### "}},
    {'P', {"#### ", "#   #", "#   #", "#### ", "#    ", "#    ", "#    "}},
    {'Q', {" ### ", "#   #", "#   #", "#   #", "# # #", "#  # ", " ## #"}},
    {'R', {"#### ", "#   #", "#   #", "#### ", "# #  ", "#  # ", "#   #"}},
    {'S', {" ####", "#    ", "#    ", " ### ", "    #", "    #", "#### "}},
    {'T', {"#####", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  "}},
    {'U', {"#   #", "#   #", "#   #", "#   #", "#   #", "#   #", " ### "}},
    {'V', {"#   #", "#   #", "#   #", "#   #", "#   #", " # # ", "  #  "}},
    {'W', {"#   #", "#   #", "#   #", "# # #", "# # #", "# # #", " # # "}},
    {'X', {"#   #", "#   #", " # # ", "  #  ", " # # ", "#   #", "#   #"}},
    {'Y', {"#   #", "#   #", " # # ", "  #  ", "  #  ", "  #  ", "  #  "}},
    {'Z', {"#####", "    #", "   # ", "  #  ", " #   ", "#    ", "#####"}},
    {'0', {" ### ", "#   #", "#  ##", "# # #", "##  #", "#   #", " ### "}},
    {'1', {"  #  ", " ##  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "}},
    {'2', {" ### ", "#   #", "    #", "   # ", "  #  ", " #   ", "#####"}},
    {'3', {"#####", "   # ", "  #  ", "   # ", "    #", "#   #", " ### "}},
    {'4', {"   # ", "  ## ", " # # ", "#  # ", "#####", "   # ", "   # "}},
    {'5', {"#####", "#    ", "#### ", "    #", "    #", "#   #", " ### "}},
    {'6', {"  ## ", " #   ", "#    ", "#### ", "#   #", "#   #", " ### "}},
    {'7', {"#####", "    #", "   # ", "  #  ", " #   ", " #   ", " #   "}},
    {'8', {" ### ", "#   #", "#   #", " ### ", "#   #", "#   #", " ### "}},
    {'9', {" ### ", "#   #", "#   #", " ####", "    #", "   # ", " ##  "}},
    {' ', {"     ", "     ", "     ", "     ", "     ", "     ", "     "}},
    {'.', {"     ", "     ", "     ", "     ", "     ", " ##  ", " ##  "}},
    {',', {"     ", "     ", "     ", "     ", " ##  ", "  #  ", " #   "}},
    {':', {"     ", " ##  ", " ##  ", "     ", " ##  ", " ##  ", "     "}},
    {'-', {"     ", "     ", "     ", "#####", "     ", "     ", "     "}},
    {'+', {"     ", "  #  ", "  #  ", "#####", "  #  ", "  #  ", "     "}},
    {'=', {"     ", "     ", "#####", "     ", "#####", "     ", "     "}},
    {'/', {"     ", "    #", "   # ", "  #  ", " #   ", "#    ", "     "}},
    {'(', {"   # ", "  #  ", " #   ", " #   ", " #   ", "  #  ", "   # "}},
    {')', {" #   ", "  #  ", "   # ", "   # ", "   # ", "  #  ", " #   "}},
    {'%', {"##   ", "##  #", "   # ", "  #  ", " #   ", "#  ##", "   ##"}},
    {'<', {"   # ", "  #  ", " #   ", "#    ", " #   ", "  #  ", "   # "}},
    {'>', {" #   ", "  #  ", "   # ", "    #", "   # ", "  #  ", " #   "}},
    {'_', {"     ", "     ", "     ", "     ", "     ", "     ", "#####"}},
    {'!', {"  #  ", "  #  ", "  #  ", "  #  ", "  #  ", "     ", "  #  "}},
    {'?', {" ### ", "#   #", "    #", "   # ", "  #  ", "     ", "  #  "}},
    {'\'', {"  #  ", "  #  ", " #   ", "     ", "     ", "     ", "     "}},
};

constexpr Glyph kUnknown = {'\0', {"#####", "#   #", "#   #", "#   #", "#   #", "#   #", "#####"}};

const Glyph& glyphFor(char c) {
  char upper = char(std::toupper(static_cast<unsigned char>(c)));
  for (const Glyph& g : kGlyphs)
    if (g.c == upper) return g;
  return kUnknown;
}

// Fills a scale x scale block whose top-left is (x, rowFromTop) in reading order.
void fillBlock(ColorTarget& t, int32_t x, int32_t rowFromTop, uint32_t scale, const glm::vec4& color) {
  for (uint32_t dy = 0; dy < scale; ++dy) {
    int32_t row = rowFromTop + int32_t(dy);
    if (row < 0 || row >= int32_t(t.height())) continue;
    uint32_t y = t.height() - 1 - uint32_t(row);  // GL rows count up from the bottom
    for (uint32_t dx = 0; dx < scale; ++dx) {
      int32_t px = x + int32_t(dx);
      if (px >= 0 && px < int32_t(t.width())) t.storePixel(uint32_t(px), y, color);
    }
  }
}

void drawGlyphs(ColorTarget& t, int32_t x, int32_t row, std::string_view text, uint32_t scale, const glm::vec4& color) {
  for (char c : text) {
    const Glyph& g = glyphFor(c);
    for (uint32_t gy = 0; gy < kGlyphHeight; ++gy)
      for (uint32_t gx = 0; gx < kGlyphWidth; ++gx)
        if (g.rows[gy][gx] == '#') fillBlock(t, x + int32_t(gx * scale), row + int32_t(gy * scale), scale, color);
    x += int32_t(kGlyphAdvance * scale);
  }
}

}  // namespace

uint32_t labelWidth(std::string_view text, uint32_t scale) {
  return text.empty() ? 0 : uint32_t(text.size() * kGlyphAdvance - 1) * scale;
}

uint32_t labelHeight(uint32_t scale) { return kGlyphHeight * scale; }

void drawLabel(ColorTarget& target, int32_t x, int32_t rowFromTop, std::string_view text, uint32_t scale,
               const glm::vec4& color, bool shadow) {
  if (shadow) {
    int32_t offset = int32_t(std::max(1u, scale / 2));
    drawGlyphs(target, x + offset, rowFromTop + offset, text, scale, glm::vec4(0.02f, 0.02f, 0.03f, 1.0f));
  }
  drawGlyphs(target, x, rowFromTop, text, scale, color);
}

}  // namespace pipette::pipeline
