// Images for web pages and JSON results: an Image encoded as PNG in memory (libpng with a
// write callback, nothing touches the disk) and wrapped as a `data:image/png;base64,` URL.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/grader/image.hpp"

namespace pipette::grader {

std::vector<uint8_t> encodePng(const Image& image);
std::string base64Encode(const uint8_t* data, size_t size);
inline std::string base64Encode(const std::string& s) { return base64Encode(reinterpret_cast<const uint8_t*>(s.data()), s.size()); }
std::string pngDataUrl(const Image& image);

}  // namespace pipette::grader
