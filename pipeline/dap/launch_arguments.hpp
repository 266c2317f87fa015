// The arguments of a DAP `launch` request (what a launch.json configuration of type "pipette"
// holds), read and checked: which shaders or which scene or .shader_test, the image size,
// uniforms, textures, and which pixel or vertex to debug. Every mistake is one message that
// names the field and shows a correct example, since a student reads it in a VS Code pop-up.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace pipette::dap {

struct LaunchArguments {
  // What to draw: a fragment shader (with a vertex shader, or fragment-only as in Shadertoy),
  // or a scene file, or a .shader_test. Exactly one of the three kinds.
  std::string vertexShader, fragmentShader, mesh;
  std::string scene;
  std::string shaderTest;
  std::optional<std::pair<uint32_t, uint32_t>> size;  // [w, h] in pixels
  struct Uniform {
    std::string name;
    std::vector<double> values;  // a number is one value; matrices column by column
  };
  std::vector<Uniform> uniforms;
  std::vector<std::pair<std::string, std::string>> textures;  // sampler name -> image path
  // What to debug: a pixel in PNG coordinates (x right, y down, origin top-left), or a vertex
  // index into the draw's vertices. Neither: the session's default.
  std::optional<std::pair<uint32_t, uint32_t>> pixel;
  std::optional<uint32_t> vertex;
  bool stopOnEntry = false;
  // Fields the server does not know (a misspelling, with the closest known name): reported
  // on the debug console, not refused, since editors add fields of their own.
  std::vector<std::string> warnings;
};

// The launch request's `arguments`. Throws RequestError (protocol.hpp) with the message.
LaunchArguments parseLaunchArguments(const nlohmann::json& arguments);

}  // namespace pipette::dap
