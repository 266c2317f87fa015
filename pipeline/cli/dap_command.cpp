// `pipette dap`: the Debug Adapter Protocol server on standard input and output, for VS Code
// (editors/vscode) and any other DAP client. Everything it debugs comes in the launch request;
// the command line takes nothing. This file turns a launch request's arguments into what
// `pipette render` would have been given (render_options.hpp), so a launch debugs exactly the
// picture render draws. Messages about malformed input go to stderr.
#include <iostream>
#include <memory>

#include "pipeline/cli/commands.hpp"
#include "pipeline/cli/render_options.hpp"
#include "pipeline/dap/protocol.hpp"
#include "pipeline/dap/server.hpp"
#include "pipeline/debugger/debug_target.hpp"

namespace pipette::cli {

namespace {

constexpr const char* kDescription =
    "serve the Debug Adapter Protocol on stdin/stdout (VS Code and other editors)\n"
    "Speaks the Debug Adapter Protocol on standard input and output, so that VS Code (the\n"
    "extension in editors/vscode) or any DAP client step-debugs one pixel's fragment shader or\n"
    "one vertex's vertex shader at source level. What to debug comes in the launch request:\n"
    "vertexShader, fragmentShader, mesh, scene, shaderTest, size, uniforms, textures, pixel or\n"
    "vertex, stopOnEntry (see docs/debugging.md, \"Debugging in VS Code\").\n";

using dap::LaunchArguments;
using dap::RequestError;

// The launch arguments as `pipette render`'s inputs: shaders or a scene, --mesh, --size,
// --set (one setting per uniform), --texture NAME=PATH.
RenderInputs renderInputsOf(const LaunchArguments& a) {
  RenderInputs in;
  if (!a.scene.empty()) in.positional.push_back(a.scene);
  if (!a.vertexShader.empty()) in.positional.push_back(a.vertexShader);
  if (!a.fragmentShader.empty()) in.positional.push_back(a.fragmentShader);
  in.meshName = a.mesh;
  if (a.size) in.sizeText = std::to_string(a.size->first) + "x" + std::to_string(a.size->second);
  for (const auto& [name, path] : a.textures) in.textureArgs.push_back(name + "=" + path);
  checkRenderInputs(in);
  for (const LaunchArguments::Uniform& u : a.uniforms) {
    pipeline::UniformSetting s;
    s.name = u.name;
    s.values = u.values;
    for (double v : u.values) s.allIntegers = s.allIntegers && v == double(int64_t(v));
    s.argument = "launch argument uniforms." + u.name;
    in.sets.push_back(s);
  }
  return in;
}

debugger::Selection selectionOf(const LaunchArguments& a, uint32_t width, uint32_t height) {
  debugger::Selection s;
  if (a.vertex) {
    s.stage = debugger::Stage::Vertex;
    s.vertex = *a.vertex;
  } else if (a.pixel) {
    s.pixel = {a.pixel->first, a.pixel->second};
  } else {
    s.pixel = {width / 2, height / 2};  // no pixel named: the middle of the picture
  }
  return s;
}

debugger::CaptureResult launch(const LaunchArguments& a) {
  try {
    if (!a.shaderTest.empty()) {
      if (!a.pixel && !a.vertex) throw RequestError("launch: a 'shaderTest' needs 'pixel' (in its window) or 'vertex'");
      return debugger::captureShaderTest(a.shaderTest, selectionOf(a, 0, 0));
    }
    RenderInputs in = renderInputsOf(a);
    std::string sceneError;
    std::optional<pipeline::Scene> scene = buildScene(in, &sceneError);
    if (!scene) throw RequestError(sceneError);
    return debugger::captureScene(*scene, renderOptionsFor(in), selectionOf(a, scene->width, scene->height));
  } catch (const UsageError& e) {
    throw RequestError(std::string("launch: ") + e.what());
  }
}

int runDap() {
  std::ios::sync_with_stdio(false);
  dap::Server server(std::cin, std::cout, std::cerr, launch);
  return server.run();
}

}  // namespace

Command addDapCommand(CLI::App& app) {
  CLI::App* c = app.add_subcommand("dap", kDescription);
  c->footer("Exit status: 0 when the client disconnects or closes the stream.");
  return {c, [] { return runDap(); }};
}

}  // namespace pipette::cli
