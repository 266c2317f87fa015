// The hints. Brightness is Rec. 709 luma of the stored (display) values; coordinates are
// GL's, bottom-left origin.
#include "pipeline/grader/difference_hints.hpp"

#include <cmath>
#include <cstdio>

namespace pipette::grader {
namespace {

float luma(glm::vec4 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

std::string format(const char* fmt, double a = 0, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c, d);
  return buf;
}

struct Brightest {
  uint32_t x = 0, row = 0;
  float luma = -1.0f;
};

Brightest brightestOf(const Image& image) {
  Brightest b;
  for (uint32_t row = 0; row < image.height; ++row)
    for (uint32_t x = 0; x < image.width; ++x)
      if (float l = luma(image.at(x, row)); l > b.luma) b = {x, row, l};
  return b;
}

// Where the pixels differ, is the student's picture darker or brighter on the whole?
std::string brightnessHint(const Image& e, const Image& a, const Plane& diff, float limit) {
  double sumE = 0, sumA = 0;
  size_t n = 0;
  for (uint32_t row = 0; row < e.height; ++row)
    for (uint32_t x = 0; x < e.width; ++x)
      if (diff.at(x, row) > limit) sumE += luma(e.at(x, row)), sumA += luma(a.at(x, row)), ++n;
  if (n == 0 || sumE <= 0) return "";
  double ratio = sumA / sumE;
  if (ratio < 0.9) return format("Where they differ, your picture is darker: %.0f%% of the expected brightness on average.", 100 * ratio);
  if (ratio > 1.1) return format("Where they differ, your picture is brighter: %.0f%% of the expected brightness on average.", 100 * ratio);
  return "";
}

// A specular highlight is the brightest spot; compare where and how bright it is.
std::string highlightHint(const Image& e, const Image& a) {
  Brightest be = brightestOf(e), ba = brightestOf(a);
  if (be.luma < 0.85f) return "";
  const double ex = be.x, ey = e.height - 1 - be.row, ax = ba.x, ay = a.height - 1 - ba.row;
  float atExpected = luma(a.at(be.x, be.row));
  double distance = std::hypot(ex - ax, ey - ay);
  if (ba.luma < be.luma - 0.15f)
    return format("The expected highlight at (%.0f, %.0f) is dimmer in yours: brightness %.2f there, ", ex, ey, atExpected) +
           format("%.2f expected; your brightest pixel is %.2f.", be.luma, ba.luma);
  if (distance > 0.05 * std::max(e.width, e.height))
    return format("Your highlight is at (%.0f, %.0f), the expected one at (%.0f, %.0f).", ax, ay, ex, ey);
  return "";
}

std::string blackHint(const Image& e, const Image& a) {
  size_t count = 0, firstX = 0, firstY = 0;
  for (uint32_t row = e.height; row-- > 0;)  // bottom row first, so the first is GL's first
    for (uint32_t x = 0; x < e.width; ++x) {
      glm::vec4 got = a.at(x, row);
      if (got.r == 0 && got.g == 0 && got.b == 0 && luma(e.at(x, row)) > 0.02f) {
        if (count++ == 0) firstX = x, firstY = e.height - 1 - row;
      }
    }
  if (count == 0) return "";
  return format("%.0f pixels are black in yours but not in the expected picture (the first at (%.0f, %.0f)): ", double(count), double(firstX),
                double(firstY)) +
         "a NaN or a negative colour reaches the output there (sqrt, pow or normalize of a value that can be negative or zero?).";
}

}  // namespace

std::vector<std::string> differenceHints(const Image& e, const Image& a, const Plane& diff, float tolerance) {
  std::vector<std::string> hints;
  for (std::string h : {blackHint(e, a), highlightHint(e, a), brightnessHint(e, a, diff, tolerance + 0.5f / 255.0f)})
    if (!h.empty()) hints.push_back(std::move(h));
  return hints;
}

}  // namespace pipette::grader
