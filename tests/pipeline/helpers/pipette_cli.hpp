// Helpers for the command-line tests: running the `pipette` tool as a subprocess from the
// repository root, temporary files, and reading back the pixels it wrote (in reading order:
// row 0 is the top of the image).
#pragma once
#include <fstream>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "pipeline/assets/image_io.hpp"
#include "tests/helpers/run_command.hpp"

namespace pipette::cli::test {

// Runs a shell command and collects its exit status and standard output.
using CliRun = pipette::test::CommandRun;
using pipette::test::runCommand;

// Runs `pipette ARGS` from the repository root: stdout and stderr together, or with
// `stderrOnly` what it wrote to stderr alone.
inline CliRun runPipette(const std::string& args, bool stderrOnly = false) {
  return runCommand(std::string("cd ") + PIPETTE_SOURCE_DIR + " && " + PIPETTE_BINARY + " " + args +
                    (stderrOnly ? " 2>&1 >/dev/null" : " 2>&1"));
}

// `pipette ARGS` is a mistake on the command line: exit status 2, and `message` in what it says.
inline void expectUsageError(const std::string& args, const std::string& message) {
  CliRun r = runPipette(args);
  EXPECT_EQ(r.status, 2) << "pipette " << args << ":\n" << r.out;
  EXPECT_NE(r.out.find(message), std::string::npos) << "pipette " << args << ":\n" << r.out;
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
