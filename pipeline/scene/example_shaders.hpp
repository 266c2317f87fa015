// The example shaders of shaders/ compiled into the binary (the build embeds them with
// pipeline/embed_shaders.cmake), so the built-in demo needs no files at run time and always
// shows exactly the shaders a student can read in the repository.
#pragma once
#include <span>
#include <string_view>

namespace pipette::pipeline {

struct ExampleShader {
  std::string_view path;  // relative to shaders/: "examples/phong.frag"
  std::string_view text;
};

std::span<const ExampleShader> exampleShaders();

// The embedded shader at `path` (as above), or nullptr.
const ExampleShader* findExampleShader(std::string_view path);

}  // namespace pipette::pipeline
