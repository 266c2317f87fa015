// Helpers for the `pipette render` tests: running the tool as a subprocess, temporary files,
// and reading back the pixels it wrote (in reading order: row 0 is the top of the image).
#pragma once
#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "pipeline/image_io.hpp"
#include "tests/support/run_command.hpp"

namespace pipette::cli::test {

using CliRun = pipette::test::CommandRun;  // stdout and stderr together

// Runs `pipette ARGS` from the repository root.
inline CliRun runPipette(const std::string& args) {
  return pipette::test::runCommand(std::string("cd ") + PIPETTE_SOURCE_DIR + " && " + PIPETTE_BINARY + " " + args +
                                   " 2>&1");
}

inline std::string tempPath(const std::string& name) { return testing::TempDir() + "pipette_cli_" + name; }

inline std::string writeTemp(const std::string& name, const std::string& text) {
  std::string path = tempPath(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Pixel (x, rowFromTop) as 0..255 floats.
inline glm::vec3 pixel(const pipeline::PngImage& image, uint32_t x, uint32_t row) {
  return {image.normalized(x, row, 0) * 255.0f, image.normalized(x, row, 1) * 255.0f, image.normalized(x, row, 2) * 255.0f};
}

inline float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

}  // namespace pipette::cli::test
