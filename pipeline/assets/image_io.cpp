// PNG reading and writing with libpng's full API (the simplified API treats 16-bit data as
// linear light and would gamma-convert texture data). libpng reports errors by longjmp; the
// functions that call it keep only trivially destructible locals between setjmp and the calls.
#include "pipeline/assets/image_io.hpp"

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

#include <png.h>

#include "pipeline/image_limits.hpp"

namespace pipette::pipeline {
namespace {

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<FILE, FileCloser>;

// libpng's error callback: remember the message, jump back to the setjmp of the caller.
struct PngErrorState {
  char message[256] = "unknown libpng error";
};

void onPngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

FilePtr openFile(const std::string& path, const char* mode, const char* what) {
  FILE* f = std::fopen(path.c_str(), mode);
  if (!f) throw ImageIoError(path + ": cannot open for " + what + " (" + std::strerror(errno) + ")");
  return FilePtr(f);
}

// Returns false (with state.message set) when libpng failed. `rows` point at top row first.
bool writeRows(FILE* file, uint32_t width, uint32_t height, int colorType, png_bytepp rows,
               PngErrorState& state) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, 8, colorType, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Writes 8-bit pixels of `channels` per pixel given bottom row first; flips to file order.
void writeBottomUp(const std::string& path, uint32_t width, uint32_t height, uint32_t channels,
                   const uint8_t* pixels) {
  if (width == 0 || height == 0) throw ImageIoError(path + ": cannot write an empty image");
  FilePtr file = openFile(path, "wb", "writing");
  // GL row 0 is the bottom of the picture; PNG row 0 is the top.
  std::vector<png_bytep> rows(height);
  for (uint32_t r = 0; r < height; ++r)
    rows[r] = const_cast<png_bytep>(pixels + size_t(height - 1 - r) * width * channels);
  PngErrorState state;
  int colorType = channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_GRAY;
  if (!writeRows(file.get(), width, height, colorType, rows.data(), state))
    throw ImageIoError(path + ": PNG write failed (" + state.message + ")");
  if (std::fflush(file.get()) != 0)
    throw ImageIoError(path + ": write failed (" + std::strerror(errno) + ")");
}

// Sets the transforms that turn any PNG into 4-channel RGBA at its own bit depth.
void expandToRgba(png_structp png, png_infop info) {
  int colorType = png_get_color_type(png, info);
  int bitDepth = png_get_bit_depth(png, info);
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colorType == PNG_COLOR_TYPE_GRAY && bitDepth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (colorType == PNG_COLOR_TYPE_GRAY || colorType == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (!(colorType & PNG_COLOR_MASK_ALPHA) && !png_get_valid(png, info, PNG_INFO_tRNS))
    png_set_filler(png, bitDepth == 16 ? 0xFFFF : 0xFF, PNG_FILLER_AFTER);
  if (bitDepth == 16) png_set_swap(png);  // PNG is big-endian; read into host uint16_t
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
}

// Reads into `image` (dimensions, bit depth) and `raw` (RGBA rows, top first, at the file's
// bit depth, 16-bit in host order); returns false with state.message set when libpng failed.
bool readRows(FILE* file, PngImage& image, std::vector<uint8_t>& raw, std::vector<png_bytep>& rows,
              PngErrorState& state) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  image.width = png_get_image_width(png, info);
  image.height = png_get_image_height(png, info);
  // The header says how much to allocate; refuse a claim past the limit before believing it.
  if (std::optional<std::string> problem = imageSizeProblem(image.width, image.height)) {
    std::snprintf(state.message, sizeof state.message, "the header claims %s", problem->c_str());
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  image.bitDepth = png_get_bit_depth(png, info) == 16 ? 16 : 8;
  expandToRgba(png, info);
  size_t rowBytes = size_t(image.width) * 4 * (image.bitDepth / 8);
  raw.assign(rowBytes * image.height, 0);
  rows.resize(image.height);
  for (uint32_t r = 0; r < image.height; ++r) rows[r] = raw.data() + r * rowBytes;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void writePngRgba8(const std::string& path, uint32_t width, uint32_t height,
                   std::span<const uint8_t> rgbaBottomUp) {
  if (rgbaBottomUp.size() < size_t(width) * height * 4)
    throw ImageIoError(path + ": pixel data smaller than " + std::to_string(width) + "x" +
                       std::to_string(height));
  writeBottomUp(path, width, height, 4, rgbaBottomUp.data());
}

void writePng(const std::string& path, const ColorTarget& target) {
  std::vector<uint8_t> rgba = target.readRgba8();
  writeBottomUp(path, target.width(), target.height(), 4, rgba.data());
}

std::vector<uint8_t> depthToGrey(const DepthBuffer& depth, float backgroundDepth) {
  std::span<const float> d = depth.values();
  float nearest = 1.0f, farthest = 0.0f;
  for (float v : d)
    if (v != backgroundDepth) nearest = std::min(nearest, v), farthest = std::max(farthest, v);
  std::vector<uint8_t> grey(d.size(), 0);
  float span = farthest - nearest;
  for (size_t i = 0; i < d.size(); ++i) {
    if (d[i] == backgroundDepth) continue;  // background stays black
    float t = span > 0.0f ? (d[i] - nearest) / span : 0.0f;  // 0 nearest .. 1 farthest
    grey[i] = uint8_t(255.0f - t * (255.0f - 48.0f) + 0.5f);
  }
  return grey;
}

void writeDepthPng(const std::string& path, const DepthBuffer& depth, float backgroundDepth) {
  std::vector<uint8_t> grey = depthToGrey(depth, backgroundDepth);
  writeBottomUp(path, depth.width(), depth.height(), 1, grey.data());
}

PngImage readPng(const std::string& path) {
  FilePtr file = openFile(path, "rb", "reading");
  png_byte signature[8] = {};
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw ImageIoError(path + ": not a PNG file");
  std::rewind(file.get());
  PngImage image;
  std::vector<uint8_t> raw;
  std::vector<png_bytep> rows;
  PngErrorState state;
  if (!readRows(file.get(), image, raw, rows, state))
    throw ImageIoError(path + ": cannot decode PNG (" + state.message + ")");
  image.channels.resize(size_t(image.width) * image.height * 4);
  if (image.bitDepth == 16)
    std::memcpy(image.channels.data(), raw.data(), raw.size());
  else
    std::copy(raw.begin(), raw.end(), image.channels.begin());
  return image;
}

}  // namespace pipette::pipeline
