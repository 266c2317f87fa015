// Scene files: a hand-writable TOML description of a Scene (docs/scene-format.md), read with
// toml++. Every mistake is a SceneError naming the file, line and column: syntax errors from
// toml++'s source regions, and unknown keys, wrong types and bad values from ours.
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>

#include "pipeline/scene/scene.hpp"

namespace pipette::pipeline {

// what(): "scene.toml:12:5: error: ..." (the form compilers use, so editors can jump to it).
class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& file, int line, int column, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_, column_;
  std::string message_;
};

// Parses `text` as the scene file `path`; relative paths in it (shaders, OBJ files) are
// resolved against the file's directory.
Scene parseScene(std::string_view text, const std::string& path);
// Reads and parses a scene file.
Scene loadSceneFile(const std::string& path);

}  // namespace pipette::pipeline
