// Textures from files and formulas: PNG (8 and 16 bits) and JPEG decoding, the picture's
// bottom row at t = 0, sRGB decoding, the layouts for cube maps, arrays and 1D textures,
// box-filtered mipmaps, integer and shadow kinds, and the errors for wrong shapes.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include <jpeglib.h>
#include <png.h>

#include <glm/vec3.hpp>

#include "pipeline/assets/image_io.hpp"
#include "pipeline/assets/jpeg_reader.hpp"
#include "pipeline/assets/texture_loader.hpp"

namespace pipette::pipeline {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("pipette_texture_loader_" + name)).string();
}

// Writes a PNG whose TOP row is `top` and bottom row `bottom` (2 pixels each, RGBA8).
std::string writeTwoRowPng(const std::string& name, std::array<uint8_t, 8> top, std::array<uint8_t, 8> bottom) {
  std::vector<uint8_t> bottomUp(bottom.begin(), bottom.end());
  bottomUp.insert(bottomUp.end(), top.begin(), top.end());
  std::string path = tempPath(name);
  writePngRgba8(path, 2, 2, bottomUp);
  return path;
}

TextureOptions nearest() {
  TextureOptions o;
  o.minFilter = o.magFilter = TextureFilter::Nearest;
  return o;
}

TEST(TextureLoader, PngBottomRowIsTZero) {
  std::string path = writeTwoRowPng("rows.png", {255, 0, 0, 255, 255, 0, 0, 255}, {0, 0, 255, 255, 0, 0, 255, 255});
  std::unique_ptr<Texture> t = loadTexture(path, {}, nearest());
  ASSERT_TRUE(t->level(0));
  EXPECT_EQ(t->level(0)->texel(0, 0, 0)[2], 1.0f);  // blue, the picture's bottom row
  EXPECT_EQ(t->level(0)->texel(0, 1, 0)[0], 1.0f);  // red on top
  EXPECT_EQ(t->levels(), 1);
}

TEST(TextureLoader, SrgbDecodesColourButNotAlpha) {
  EXPECT_FLOAT_EQ(srgbToLinear(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(srgbToLinear(1.0f), 1.0f);
  EXPECT_NEAR(srgbToLinear(0.5f), 0.214041f, 1e-5f);
  EXPECT_NEAR(srgbToLinear(0.04f), 0.04f / 12.92f, 1e-7f);  // the linear segment
  std::string path = writeTwoRowPng("srgb.png", {128, 128, 128, 128, 128, 128, 128, 128}, {128, 128, 128, 128, 128, 128, 128, 128});
  TextureOptions o = nearest();
  o.srgb = true;
  std::unique_ptr<Texture> t = loadTexture(path, {}, o);
  EXPECT_NEAR(t->level(0)->texel(0, 0, 0)[0], srgbToLinear(128 / 255.0f), 1e-6f);
  EXPECT_FLOAT_EQ(t->level(0)->texel(0, 0, 0)[3], 128 / 255.0f);
}

TEST(TextureLoader, MipmapsAreBoxFiltered) {
  // 4x2: columns 0, 1, 0, 1 -> level 1 (2x1) averages to 0.5, level 2 (1x1) 0.5.
  std::vector<float> rgba;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) rgba.insert(rgba.end(), {float(x & 1), float(y), 0, 1});
  std::vector<TextureLevel> levels = generateMipmaps(TextureLevel{4, 2, 1, rgba}, 2);
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[1].width, 2);
  EXPECT_EQ(levels[1].height, 1);
  EXPECT_FLOAT_EQ(levels[1].texel(1, 0, 0)[0], 0.5f);
  EXPECT_FLOAT_EQ(levels[1].texel(1, 0, 0)[1], 0.5f);
  EXPECT_FLOAT_EQ(levels[2].texel(0, 0, 0)[0], 0.5f);
  // Layers stay apart: a 2x2 array of 2 layers goes to 1x1 with 2 layers.
  std::vector<TextureLevel> array = generateMipmaps(TextureLevel{2, 2, 2, std::vector<float>(32, 1.0f)}, 2);
  ASSERT_EQ(array.size(), 2u);
  EXPECT_EQ(array[1].depth, 2);
  // The default (trilinear) filter makes a complete chain.
  std::string path = writeTwoRowPng("mips.png", {}, {});
  std::unique_ptr<Texture> t = loadTexture(path, {}, TextureOptions{});
  EXPECT_EQ(t->levels(), 2);
  EXPECT_TRUE(t->complete());
}

TEST(TextureLoader, CubeStripsArraysAnd1D) {
  // A 6x1 strip: faces +X -X +Y -Y +Z -Z of grey 0, 1/5 ... 1.
  std::vector<uint8_t> strip;
  for (int f = 0; f < 6; ++f) strip.insert(strip.end(), {uint8_t(f * 51), 0, 0, 255});
  std::string path = tempPath("strip.png");
  writePngRgba8(path, 6, 1, strip);
  SamplerKind cube;
  cube.dim = interp::ImageDim::Cube;
  std::unique_ptr<Texture> t = loadTexture(path, cube, nearest());
  EXPECT_EQ(t->level(0)->depth, 6);
  EXPECT_FLOAT_EQ(t->level(0)->texel(0, 0, 4)[0], 204 / 255.0f);
  SamplerKind oneD;
  oneD.dim = interp::ImageDim::Dim1D;
  EXPECT_EQ(loadTexture(path, oneD, nearest())->level(0)->width, 6);
  SamplerKind array;
  array.arrayed = true;  // 6x1 cannot be square layers
  EXPECT_THROW(loadTexture(path, array, nearest()), ImageIoError);
  std::string rows = writeTwoRowPng("layers.png", {255, 0, 0, 255, 255, 0, 0, 255}, {0, 255, 0, 255, 0, 255, 0, 255});
  SamplerKind oneDArray;
  oneDArray.dim = interp::ImageDim::Dim1D;
  oneDArray.arrayed = true;
  std::unique_ptr<Texture> a = loadTexture(rows, oneDArray, nearest());
  EXPECT_EQ(a->size(0), (std::array<int32_t, 3>{2, 2, 0}));
  EXPECT_EQ(a->level(0)->texel(0, 0, 0)[0], 1.0f);  // layer 0 is the top row
}

TEST(TextureLoader, IntegerAndShadowKinds) {
  std::string path = writeTwoRowPng("ints.png", {7, 200, 0, 255, 7, 200, 0, 255}, {7, 200, 0, 255, 7, 200, 0, 255});
  SamplerKind ints;
  ints.format = TexelFormat::Uint;
  std::unique_ptr<Texture> t = loadTexture(path, ints, TextureOptions{});
  EXPECT_EQ(t->level(0)->texel(0, 0, 0)[1], 200.0f);  // the raw value
  EXPECT_TRUE(t->complete());                          // filtering forced to nearest
  SamplerKind shadow;
  shadow.shadow = true;
  std::unique_ptr<Texture> s = loadTexture(path, shadow, nearest());
  EXPECT_TRUE(s->depthFormat());
  EXPECT_TRUE(s->sampler().compareEnable);
}

// Writes a 2x1 JPEG at quality 100: left white, right black.
std::string writeJpeg(const std::string& name) {
  std::string path = tempPath(name);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  jpeg_compress_struct c{};
  jpeg_error_mgr err{};
  c.err = jpeg_std_error(&err);
  jpeg_create_compress(&c);
  jpeg_stdio_dest(&c, f);
  c.image_width = 16, c.image_height = 8, c.input_components = 3, c.in_color_space = JCS_RGB;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 100, TRUE);
  jpeg_start_compress(&c, TRUE);
  std::vector<uint8_t> row(16 * 3);
  for (int x = 0; x < 16; ++x) row[x * 3] = row[x * 3 + 1] = row[x * 3 + 2] = x < 8 ? 255 : 0;
  while (c.next_scanline < c.image_height) {
    JSAMPROW rows[1] = {row.data()};
    jpeg_write_scanlines(&c, rows, 1);
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);
  std::fclose(f);
  return path;
}

TEST(TextureLoader, JpegDecodesToRgba) {
  std::string path = writeJpeg("two.jpg");
  PngImage image = readImageFile(path);
  EXPECT_EQ(image.width, 16u);
  EXPECT_EQ(image.height, 8u);
  EXPECT_GE(image.channels[0], 250);           // white on the left
  EXPECT_LE(image.channels[15 * 4], 5);        // black on the right
  EXPECT_EQ(image.channels[3], 255);           // opaque
  std::unique_ptr<Texture> t = loadTexture(path, {}, nearest());
  EXPECT_EQ(t->size(0), (std::array<int32_t, 3>{16, 8, 0}));
  EXPECT_THROW(readImageFile(tempPath("missing.png")), ImageIoError);
}

// A 1x1 16-bit RGB PNG holding (65535, 32768, 1) (big-endian samples, as PNG stores them).
std::string write16BitPng(const std::string& name) {
  std::string path = tempPath(name);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_IHDR(png, info, 1, 1, 16, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_byte row[6] = {0xFF, 0xFF, 0x80, 0x00, 0x00, 0x01};
  png_write_row(png, row);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  return path;
}

TEST(TextureLoader, SixteenBitPngKeepsItsPrecision) {
  std::unique_ptr<Texture> t = loadTexture(write16BitPng("deep.png"), {}, nearest());
  const float* texel = t->level(0)->texel(0, 0, 0);
  EXPECT_FLOAT_EQ(texel[0], 1.0f);
  EXPECT_FLOAT_EQ(texel[1], 32768.0f / 65535.0f);
  EXPECT_FLOAT_EQ(texel[2], 1.0f / 65535.0f);  // below one 8-bit step
  EXPECT_FLOAT_EQ(texel[3], 1.0f);
  SamplerKind ints;
  ints.format = TexelFormat::Uint;
  EXPECT_EQ(loadTexture(write16BitPng("deep_uint.png"), ints, nearest())->level(0)->texel(0, 0, 0)[1], 32768.0f);
}

TEST(TextureLoader, GeneratedImagesFitEverySamplerKind) {
  SamplerKind cube;
  cube.dim = interp::ImageDim::Cube;
  std::unique_ptr<Texture> sky = loadTexture("checkerboard", cube, nearest());
  EXPECT_EQ(sky->size(0), (std::array<int32_t, 3>{64, 64, 0}));
  EXPECT_EQ(sky->level(0)->depth, 6);
  const float* posZ = sky->level(0)->texel(0, 0, 4);  // a white tile of +Z (the picture's top-left), tinted blue
  EXPECT_EQ(glm::vec3(posZ[0], posZ[1], posZ[2]), glm::vec3(0.25f, 0.25f, 1.0f));
  SamplerKind volume;
  volume.dim = interp::ImageDim::Dim3D;
  EXPECT_EQ(loadTexture("uv", volume, nearest())->size(0), (std::array<int32_t, 3>{64, 64, 4}));
  SamplerKind ints;
  ints.format = TexelFormat::Int;
  EXPECT_EQ(loadTexture("rgbw", ints, nearest())->level(0)->texel(0, 0, 0)[0], 255.0f);
}

}  // namespace
}  // namespace pipette::pipeline
