// The built-in demo of `pipette render` with no arguments: one UV sphere shaded flat, Gouraud
// and Phong side by side with the example shaders, each panel labelled, so the difference the
// lecture describes (facets; a smeared highlight; a round sharp one) is visible at a glance.
#pragma once
#include <cstdint>

#include "pipeline/scene/scene.hpp"

namespace pipette::pipeline {

constexpr uint32_t kDemoWidth = 1200, kDemoHeight = 400;

// Three panels in one row, each a third of `width` (the last takes any remainder).
Scene makeDemoScene(uint32_t width = kDemoWidth, uint32_t height = kDemoHeight);

}  // namespace pipette::pipeline
