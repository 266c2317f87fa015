// JPEG files in, through libjpeg(-turbo): baseline and progressive, greyscale or colour,
// decoded to 8-bit RGBA in the same PngImage layout as readPng (top row first, alpha 255).
#pragma once
#include <string>

#include "pipeline/assets/image_io.hpp"

namespace pipette::pipeline {

// Throws ImageIoError naming the file when it cannot be opened or decoded.
PngImage readJpeg(const std::string& path);

// A PNG or a JPEG, told apart by the file's first bytes (not by its name).
PngImage readImageFile(const std::string& path);

}  // namespace pipette::pipeline
