// PNG I/O: round trip of a small image with the GL bottom-left origin, 16-bit and palette
// files expanded to RGBA, the depth view, and errors that name the file.
#include "pipeline/assets/image_io.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <png.h>

namespace pipette::pipeline {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("pipette_image_io_" + name)).string();
}

// Writes a PNG with libpng directly, rows top first, for the reader tests.
void writeRawPng(const std::string& path, uint32_t w, uint32_t h, int bitDepth, int colorType,
                 const std::vector<uint8_t>& data, const std::vector<png_color>& palette = {}) {
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, w, h, bitDepth, colorType, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!palette.empty()) png_set_PLTE(png, info, palette.data(), int(palette.size()));
  png_write_info(png, info);
  size_t rowBytes = data.size() / h;
  for (uint32_t r = 0; r < h; ++r) png_write_row(png, data.data() + r * rowBytes);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

TEST(ImageIo, RoundTripPutsWindowRowZeroAtTheBottom) {
  ColorTarget t(3, 2, ColorFormat::Rgba8Unorm);
  t.clear({0, 0, 0, 1});
  t.storePixel(0, 0, {1, 0, 0, 1});        // bottom-left: red
  t.storePixel(2, 1, {0, 0, 1, 0.5f});     // top-right: blue, half alpha (128)
  std::string path = tempPath("roundtrip.png");
  writePng(path, t);
  PngImage img = readPng(path);
  ASSERT_EQ(img.width, 3u);
  ASSERT_EQ(img.height, 2u);
  EXPECT_EQ(img.bitDepth, 8u);
  auto px = [&](uint32_t x, uint32_t row, uint32_t c) { return img.channels[(row * 3 + x) * 4 + c]; };
  // PNG row 1 (the bottom) holds window row 0.
  EXPECT_EQ(px(0, 1, 0), 255);
  EXPECT_EQ(px(0, 1, 3), 255);
  EXPECT_EQ(px(0, 0, 0), 0);
  EXPECT_EQ(px(2, 0, 2), 255);
  EXPECT_EQ(px(2, 0, 3), 128);
  EXPECT_EQ(px(1, 0, 0), 0);
  EXPECT_EQ(px(1, 0, 3), 255);
  // Every byte survives: reading back equals the target flipped.
  std::vector<uint8_t> bytes = t.readRgba8();
  for (uint32_t y = 0; y < 2; ++y)
    for (uint32_t x = 0; x < 3; ++x)
      for (uint32_t c = 0; c < 4; ++c) EXPECT_EQ(px(x, 1 - y, c), bytes[(y * 3 + x) * 4 + c]);
  std::filesystem::remove(path);
}

TEST(ImageIo, Reads16BitGreyAsRgbaKeepingPrecision) {
  std::string path = tempPath("grey16.png");
  // 2x1, big-endian samples 0x1234 and 0xFFFF.
  writeRawPng(path, 2, 1, 16, PNG_COLOR_TYPE_GRAY, {0x12, 0x34, 0xFF, 0xFF});
  PngImage img = readPng(path);
  EXPECT_EQ(img.bitDepth, 16u);
  EXPECT_EQ(img.maxValue(), 65535u);
  EXPECT_EQ(img.channels, (std::vector<uint16_t>{0x1234, 0x1234, 0x1234, 0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF}));
  EXPECT_FLOAT_EQ(img.normalized(0, 0, 0), float(0x1234) / 65535.0f);
  std::filesystem::remove(path);
}

TEST(ImageIo, ReadsPaletteAndRgbExpandedToRgba) {
  std::string path = tempPath("palette.png");
  writeRawPng(path, 2, 1, 8, PNG_COLOR_TYPE_PALETTE, {1, 0}, {{10, 20, 30}, {200, 100, 50}});
  PngImage img = readPng(path);
  EXPECT_EQ(img.channels, (std::vector<uint16_t>{200, 100, 50, 255, 10, 20, 30, 255}));
  writeRawPng(path, 1, 2, 8, PNG_COLOR_TYPE_RGB, {1, 2, 3, 4, 5, 6});
  img = readPng(path);
  EXPECT_EQ(img.channels, (std::vector<uint16_t>{1, 2, 3, 255, 4, 5, 6, 255}));
  std::filesystem::remove(path);
}

TEST(ImageIo, DepthViewIsNearBrightFarDarkBackgroundBlack) {
  DepthBuffer d(4, 1);
  d.clear(1.0f);
  d.store(0, 0, 0.5f);   // nearest  -> 255
  d.store(1, 0, 0.75f);  // farthest -> 48
  d.store(2, 0, 0.625f); // halfway  -> 255 - 0.5*207 = 151.5 -> 152
  EXPECT_EQ(depthToGrey(d, 1.0f), (std::vector<uint8_t>{255, 48, 152, 0}));
  std::string path = tempPath("depth.png");
  writeDepthPng(path, d, 1.0f);
  PngImage img = readPng(path);
  EXPECT_EQ(img.channels[0], 255);
  EXPECT_EQ(img.channels[4 * 3], 0);
  std::filesystem::remove(path);
}

TEST(ImageIo, ErrorsNameTheFile) {
  try {
    readPng("/nonexistent/dir/missing.png");
    FAIL();
  } catch (const ImageIoError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/missing.png"), std::string::npos);
  }
  std::string path = tempPath("notapng.png");
  std::ofstream(path) << "hello, this is not a png file";
  try {
    readPng(path);
    FAIL();
  } catch (const ImageIoError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": not a PNG"), std::string::npos);
  }
  // A truncated PNG: the signature is right, the rest is cut short.
  ColorTarget t(8, 8, ColorFormat::Rgba8Unorm);
  writePng(path, t);
  std::filesystem::resize_file(path, 40);
  try {
    readPng(path);
    FAIL();
  } catch (const ImageIoError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": cannot decode PNG"), std::string::npos) << e.what();
  }
  EXPECT_THROW(writePng("/nonexistent/dir/out.png", t), ImageIoError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace pipette::pipeline
