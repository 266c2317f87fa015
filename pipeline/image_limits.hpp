// The largest image Pipette reads, renders or writes. Every size that comes from input (a PNG
// or JPEG header, a .shader_test SIZE line, a scene's [output] size, --size) is checked here
// before anything is allocated, and a larger one is refused with the limit named (docs/errors.md).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace pipette::pipeline {

// GL_MAX_TEXTURE_SIZE and GL_MAX_RENDERBUFFER_SIZE on today's desktop GPUs (and llvmpipe).
inline constexpr uint64_t kMaxImageSide = 16384;
// 8192 x 8192. A render target of this size is 64 Mi pixels x (4 bytes colour + 4 bytes depth),
// 512 MB; a 16-bit RGBA texture read at this size is 512 MB of file pixels plus its float copy.
// Both stay inside the memory of a student's laptop and of a grading container.
inline constexpr uint64_t kMaxImagePixels = 8192ull * 8192ull;

// Why `width` x `height` cannot be an image ("each side must be 1 to 16384 pixels", ...), or
// nothing when it can.
inline std::optional<std::string> imageSizeProblem(uint64_t width, uint64_t height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    return size + ": each side must be 1 to " + std::to_string(kMaxImageSide) + " pixels";
  if (width * height > kMaxImagePixels)
    return size + " is " + std::to_string(width * height) + " pixels; Pipette's limit is " +
           std::to_string(kMaxImagePixels) + " (8192x8192)";
  return std::nullopt;
}

}  // namespace pipette::pipeline
