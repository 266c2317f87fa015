// The teaching views of `pipette render`: the overdraw heat map (how many fragments were shaded
// at each pixel, with a legend) and the edge list the wireframe view draws over the image. The
// depth view is image_io's writeDepthPng.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "pipeline/framebuffer.hpp"

namespace pipette::pipeline {

// The heat colour of a fragment count: 0 black, then blue, cyan, green, yellow, orange, red,
// and white for kOverdrawScale or more.
constexpr uint32_t kOverdrawScale = 8;
glm::vec4 overdrawColor(uint32_t count);

// The heat map of `counts` (width * height, bottom row first) with a legend strip below it
// naming each colour's count and the maximum.
ColorTarget overdrawImage(const std::vector<uint32_t>& counts, uint32_t width, uint32_t height);

// Each edge of a triangle list once (a < b, in first-seen order), as a line list.
std::vector<uint32_t> triangleEdges(const std::vector<uint32_t>& triangleIndices);

}  // namespace pipette::pipeline
