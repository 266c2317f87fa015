// Reading a launch request's arguments (see launch_arguments.hpp). The checks are of form
// only (types, ranges, which fields go together); whether the files exist and compile is the
// debug session's to say, with file:line:col.
#include "pipeline/dap/launch_arguments.hpp"

#include <cmath>

#include "frontend/closest_name.hpp"
#include "pipeline/dap/protocol.hpp"

namespace pipette::dap {

namespace {

// The fields of a launch configuration that belong to the editor, not to us.
bool isEditorField(const std::string& key) {
  static const char* const kEditorFields[] = {"type", "request", "name", "preLaunchTask", "postDebugTask",
                                              "internalConsoleOptions", "debugServer", "presentation",
                                              "noDebug", "windows", "linux", "osx", "suppressMultipleSessionWarning"};
  if (key.starts_with("__")) return true;  // VS Code's own: __sessionId, __configurationTarget
  for (const char* f : kEditorFields)
    if (key == f) return true;
  return false;
}

const std::vector<std::string> kFields = {"vertexShader", "fragmentShader", "mesh", "scene", "shaderTest", "size",
                                          "uniforms", "textures", "pixel", "vertex", "stopOnEntry"};

std::string readPath(const json& value, const std::string& field) {
  if (!value.is_string() || value.get<std::string>().empty())
    throw RequestError("launch: '" + field + "' must be a file path (a string), like \"${workspaceFolder}/shade.frag\"");
  return value.get<std::string>();
}

// A whole number from `min` to `max`.
uint32_t readCount(const json& value, const std::string& what, uint32_t min, uint32_t max) {
  if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() != std::floor(value.get<double>()) ||
      value.get<double>() < min || value.get<double>() > max)
    throw RequestError("launch: " + what + " must be a whole number from " + std::to_string(min) + " to " +
                       std::to_string(max));
  return uint32_t(value.get<double>());
}

std::pair<uint32_t, uint32_t> readPair(const json& value, const std::string& field, const char* example, uint32_t min,
                                       uint32_t max) {
  if (!value.is_array() || value.size() != 2)
    throw RequestError("launch: '" + field + "' must be two whole numbers, like " + example);
  return {readCount(value[0], "'" + field + "'[0]", min, max), readCount(value[1], "'" + field + "'[1]", min, max)};
}

std::vector<LaunchArguments::Uniform> readUniforms(const json& value) {
  if (!value.is_object())
    throw RequestError("launch: 'uniforms' must be an object of name -> number or array of numbers, like "
                       "{\"uShininess\": 32, \"uLightDir\": [0.5, 1, 0.2]}");
  std::vector<LaunchArguments::Uniform> out;
  for (const auto& [name, v] : value.items()) {
    LaunchArguments::Uniform u{name, {}};
    auto add = [&](const json& n) {
      if (n.is_boolean()) u.values.push_back(n.get<bool>() ? 1 : 0);
      else if (n.is_number() && std::isfinite(n.get<double>())) u.values.push_back(n.get<double>());
      else throw RequestError("launch: uniform '" + name + "' must be a number, true/false, or an array of them");
    };
    if (v.is_array()) {
      if (v.empty() || v.size() > 16) throw RequestError("launch: uniform '" + name + "' needs 1 to 16 numbers (a mat4 has 16)");
      for (const json& n : v) add(n);
    } else {
      add(v);
    }
    out.push_back(std::move(u));
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> readTextures(const json& value) {
  if (!value.is_object())
    throw RequestError("launch: 'textures' must be an object of sampler name -> image path, like {\"uTex\": \"brick.png\"}");
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [name, v] : value.items()) out.emplace_back(name, readPath(v, "textures." + name));
  return out;
}

// Which fields go together: one kind of input, pixel or vertex, and no mesh for a scene.
void checkCombination(const LaunchArguments& a) {
  int kinds = (!a.fragmentShader.empty() || !a.vertexShader.empty()) + !a.scene.empty() + !a.shaderTest.empty();
  if (kinds == 0)
    throw RequestError("launch: say what to debug: 'fragmentShader' (and 'vertexShader'), or 'scene', or 'shaderTest'");
  if (kinds > 1) throw RequestError("launch: give shaders, or 'scene', or 'shaderTest': one of the three, not several");
  if (!a.vertexShader.empty() && a.fragmentShader.empty())
    throw RequestError("launch: a 'vertexShader' needs its 'fragmentShader' too");
  if (!a.mesh.empty() && a.fragmentShader.empty())
    throw RequestError("launch: 'mesh' is for a vertex + fragment shader pair; a scene file names each object's mesh");
  if (a.pixel && a.vertex) throw RequestError("launch: give 'pixel' (a fragment to debug) or 'vertex', not both");
}

}  // namespace

LaunchArguments parseLaunchArguments(const json& arguments) {
  if (!arguments.is_object()) throw RequestError("launch: the request has no arguments object");
  LaunchArguments a;
  for (const auto& [key, value] : arguments.items()) {
    if (key == "vertexShader") a.vertexShader = readPath(value, key);
    else if (key == "fragmentShader") a.fragmentShader = readPath(value, key);
    else if (key == "mesh") a.mesh = readPath(value, key);
    else if (key == "scene") a.scene = readPath(value, key);
    else if (key == "shaderTest") a.shaderTest = readPath(value, key);
    else if (key == "size") a.size = readPair(value, key, "[800, 600]", 1, 16384);
    else if (key == "uniforms") a.uniforms = readUniforms(value);
    else if (key == "textures") a.textures = readTextures(value);
    else if (key == "pixel") a.pixel = readPair(value, key, "[400, 300] (x from the left, y from the top)", 0, 16383);
    else if (key == "vertex") a.vertex = readCount(value, "'vertex'", 0, 1u << 30);
    else if (key == "stopOnEntry") {
      if (!value.is_boolean()) throw RequestError("launch: 'stopOnEntry' must be true or false");
      a.stopOnEntry = value.get<bool>();
    } else if (!isEditorField(key)) {
      std::string near = frontend::closestName(key, kFields);
      a.warnings.push_back("launch: unknown field '" + key + "' ignored" + (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
  }
  checkCombination(a);
  if (a.pixel && a.size && (a.pixel->first >= a.size->first || a.pixel->second >= a.size->second))
    throw RequestError("launch: 'pixel' [" + std::to_string(a.pixel->first) + ", " + std::to_string(a.pixel->second) +
                       "] is outside the " + std::to_string(a.size->first) + "x" + std::to_string(a.size->second) +
                       " image (x from 0 to " + std::to_string(a.size->first - 1) + ", y from 0 to " +
                       std::to_string(a.size->second - 1) + ")");
  return a;
}

}  // namespace pipette::dap
