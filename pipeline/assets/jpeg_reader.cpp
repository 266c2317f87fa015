// libjpeg reports errors through a callback that must not return: it longjmps back to the
// decoder's caller here, which turns the message into an ImageIoError.
#include "pipeline/assets/jpeg_reader.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include <jpeglib.h>

#include "pipeline/image_limits.hpp"

namespace pipette::pipeline {

namespace {

struct JpegError {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = {};
};

void onJpegError(j_common_ptr info) {
  auto* error = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, error->message);
  std::longjmp(error->jump, 1);
}

// Decodes scanlines into `image`; false (with error->message) on a corrupt file.
bool decode(std::FILE* file, jpeg_decompress_struct& info, JpegError& error, PngImage& image,
            std::vector<uint8_t>& row) {
  if (setjmp(error.jump)) return false;
  jpeg_create_decompress(&info);
  jpeg_stdio_src(&info, file);
  jpeg_read_header(&info, TRUE);
  // The frame header says how much to allocate; refuse a claim past the limit first.
  if (std::optional<std::string> problem = imageSizeProblem(info.image_width, info.image_height)) {
    std::snprintf(error.message, sizeof error.message, "the header claims %s", problem->c_str());
    return false;
  }
  info.out_color_space = info.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&info);
  image.width = info.output_width;
  image.height = info.output_height;
  image.bitDepth = 8;
  image.channels.assign(size_t(image.width) * image.height * 4, 255);
  const uint32_t n = uint32_t(info.output_components);
  row.resize(size_t(image.width) * n);
  while (info.output_scanline < info.output_height) {
    const uint32_t y = info.output_scanline;
    JSAMPROW rows[1] = {row.data()};
    jpeg_read_scanlines(&info, rows, 1);
    for (uint32_t x = 0; x < image.width; ++x)
      for (uint32_t c = 0; c < 3; ++c) image.channels[(size_t(y) * image.width + x) * 4 + c] = row[x * n + (n == 1 ? 0 : c)];
  }
  jpeg_finish_decompress(&info);
  return true;
}

}  // namespace

PngImage readJpeg(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) throw ImageIoError(path + ": cannot open for reading (" + std::strerror(errno) + ")");
  jpeg_decompress_struct info{};
  JpegError error{};
  info.err = jpeg_std_error(&error.manager);
  error.manager.error_exit = onJpegError;
  PngImage image;
  std::vector<uint8_t> row;
  bool ok = decode(file.get(), info, error, image, row);
  jpeg_destroy_decompress(&info);
  if (!ok) throw ImageIoError(path + ": cannot decode JPEG (" + error.message + ")");
  return image;
}

PngImage readImageFile(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) throw ImageIoError(path + ": cannot open for reading (" + std::strerror(errno) + ")");
  unsigned char magic[3] = {};
  size_t n = std::fread(magic, 1, 3, file.get());
  if (n == 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) return readJpeg(path);
  if (n == 3 && magic[0] == 0x89 && magic[1] == 'P' && magic[2] == 'N') return readPng(path);
  throw ImageIoError(path + ": not a PNG or JPEG image");
}

}  // namespace pipette::pipeline
