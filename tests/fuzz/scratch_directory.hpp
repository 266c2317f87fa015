// A folder of the fuzzing process's own for the inputs that readers take by path, removed
// when the process exits. An OBJ's `mtllib` and a scene's relative paths resolve against it,
// so they find nothing of anyone else's.
#pragma once
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace pipette::fuzz {

class ScratchDirectory {
 public:
  ScratchDirectory();
  ~ScratchDirectory();
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  // Writes `bytes` to the file `name` in the folder (replacing it) and returns its path.
  std::string write(const std::string& name, std::span<const uint8_t> bytes) const;
  std::string pathOf(const std::string& name) const;

 private:
  std::filesystem::path path_;
};

// The process's one scratch folder, made on first use.
const ScratchDirectory& scratch();

}  // namespace pipette::fuzz
