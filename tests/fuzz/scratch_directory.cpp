// The fuzzing process's scratch folder (scratch_directory.hpp): named by the process id, so
// that fuzzers and the regression test running at once never share a file.
#include "tests/fuzz/scratch_directory.hpp"

#include <fstream>
#include <system_error>
#include <unistd.h>

namespace pipette::fuzz {

namespace fs = std::filesystem;

ScratchDirectory::ScratchDirectory()
    : path_(fs::temp_directory_path() / ("pipette-fuzz-" + std::to_string(::getpid()))) {
  fs::create_directories(path_);
}

ScratchDirectory::~ScratchDirectory() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

std::string ScratchDirectory::write(const std::string& name, std::span<const uint8_t> bytes) const {
  std::string path = pathOf(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  return path;
}

std::string ScratchDirectory::pathOf(const std::string& name) const { return (path_ / name).string(); }

const ScratchDirectory& scratch() {
  static const ScratchDirectory directory;
  return directory;
}

}  // namespace pipette::fuzz
