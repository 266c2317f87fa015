// `pipette debug`: step through one pixel's fragment shader or one vertex's vertex shader at
// source level. Takes everything `pipette render` takes (render_options.hpp) or a
// .shader_test file, and which invocation (--pixel, --fragment, --vertex, --draw); then opens
// the REPL (pipeline/debugger/repl/) on a terminal, runs a --script or the commands piped in,
// or writes the whole execution as --trace JSON. Exit 1 on an error, 2 on a bad command line.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "frontend/diagnostic.hpp"
#include "pipeline/cli/commands.hpp"
#include "pipeline/cli/render_options.hpp"
#include "pipeline/debugger/debug_session.hpp"
#include "pipeline/debugger/debug_target.hpp"
#include "pipeline/debugger/repl/line_reader.hpp"
#include "pipeline/debugger/repl/repl.hpp"
#include "pipeline/debugger/trace_json.hpp"

namespace pipette::cli {

namespace {

namespace fe = pipette::frontend;
namespace dbg = pipette::debugger;

constexpr const char* kDescription =
    "step-debug one pixel or one vertex of a shader, at source level, in a gdb-like REPL\n"
    "  pipette debug VERT FRAG --pixel X,Y      the fragments at pixel X,Y of the PNG render writes\n"
    "  pipette debug FRAG --pixel X,Y           a fragment-only shader (Shadertoy, Book of Shaders)\n"
    "  pipette debug SCENE.toml --pixel X,Y     a scene file\n"
    "  pipette debug TEST.shader_test --pixel X,Y   a piglit test (X,Y a pixel of its window)\n"
    "  pipette debug VERT FRAG --vertex N       the vertex shader for vertex N of the mesh\n"
    "X,Y are the PNG's coordinates as an image viewer shows them: x to the right, y down, from\n"
    "the top-left corner. Type 'help' at the (pipette) prompt for the commands.\n";

struct DebugArgs {
  RenderInputs inputs;
  std::string pixelText, scriptPath, tracePath;
  std::optional<uint32_t> fragment, vertex, draw;
};

bool isShaderTest(const std::string& path) { return path.ends_with(".shader_test"); }

dbg::Selection selectionOf(const DebugArgs& a) {
  if (a.pixelText.empty() && !a.vertex)
    throw UsageError("say what to debug: --pixel X,Y (a pixel of the image, as your image viewer shows it) or --vertex N");
  if (!a.pixelText.empty() && a.vertex) throw UsageError("give --pixel X,Y or --vertex N, not both");
  if (a.fragment && a.vertex) throw UsageError("--fragment N picks one of the fragments at a --pixel; a --vertex has none");
  if (!a.scriptPath.empty() && !a.tracePath.empty())
    throw UsageError("--trace writes the run without a REPL, so it takes no --script");
  dbg::Selection s;
  s.draw = a.draw.value_or(0);
  if (a.vertex) {
    s.stage = dbg::Stage::Vertex;
    s.vertex = *a.vertex;
    return s;
  }
  std::optional<dbg::PixelCoord> pixel = dbg::parsePixel(a.pixelText);
  if (!pixel) throw UsageError("--pixel takes X,Y in whole pixels, like --pixel 400,300 (got '" + a.pixelText + "')");
  s.pixel = *pixel;
  s.fragment = a.fragment;
  return s;
}

dbg::CaptureResult capture(DebugArgs& a, const dbg::Selection& selection, bool& sceneError) {
  checkRenderInputs(a.inputs);
  const std::vector<std::string>& files = a.inputs.files;
  if (files.size() == 1 && isShaderTest(files[0])) {
    if (!a.inputs.images.empty() || !a.inputs.sets.empty() || !a.inputs.textureArgs.empty() || a.inputs.size ||
        !a.inputs.meshName.empty())
      throw UsageError("a .shader_test brings its own shaders, uniforms, textures and window; give it alone");
    return dbg::captureShaderTest(files[0], selection);
  }
  for (const std::string& f : files)
    if (isShaderTest(f)) throw UsageError("debug one .shader_test at a time, without other shader files");
  std::optional<pipeline::Scene> scene = buildScene(a.inputs);
  if (!scene) {
    sceneError = true;
    return {};
  }
  return dbg::captureScene(*scene, renderOptionsFor(a.inputs), selection);
}

// The commands come from --script, else from a terminal (libedit), else from the pipe.
int runRepl(const DebugArgs& a, dbg::DebugSession& session) {
  dbg::repl::Repl repl(session, std::cout);
  std::ifstream script;
  std::unique_ptr<dbg::repl::LineReader> reader;
  if (!a.scriptPath.empty()) {
    script.open(a.scriptPath);
    if (!script) return std::fprintf(stderr, "pipette debug: cannot read the script %s\n", a.scriptPath.c_str()), 1;
    reader = dbg::repl::makeStreamReader(script);
  } else if (isatty(STDIN_FILENO)) {
    reader = dbg::repl::makeTerminalReader(
        [&repl](std::string_view before, std::string_view) { return repl.completions(before); });
  } else {
    reader = dbg::repl::makeStreamReader(std::cin);
  }
  return repl.run(*reader);
}

int runDebug(DebugArgs& a) {
  dbg::Selection selection = selectionOf(a);
  bool sceneError = false;
  dbg::CaptureResult result = capture(a, selection, sceneError);
  if (sceneError) return 1;
  std::fputs(fe::formatDiagnostics(result.diagnostics).c_str(), stderr);
  if (!result.ok()) {
    if (!result.error.empty()) std::fprintf(stderr, "pipette debug: %s\n", result.error.c_str());
    return 1;
  }
  if (!a.tracePath.empty()) {
    std::string error;
    if (!dbg::writeTrace(*result.capture, a.tracePath, error)) return std::fprintf(stderr, "pipette debug: %s\n", error.c_str()), 1;
    std::printf("wrote %s (%zu steps of the %s shader)\n", a.tracePath.c_str(), result.capture->lane().steps.size(),
                result.capture->stage == dbg::Stage::Vertex ? "vertex" : "fragment");
    return 0;
  }
  dbg::DebugSession session(result.capture);
  return runRepl(a, session);
}

}  // namespace

Command addDebugCommand(CLI::App& app) {
  auto a = std::make_shared<DebugArgs>();
  CLI::App* c = app.add_subcommand("debug", kDescription);
  c->footer("The REPL reads a terminal with line editing and history; with --script FILE, or with\n"
            "commands piped in, it prints no prompt, and a command that fails makes the exit status 1.\n"
            "Diagnostics go to stderr (file:line:col). Exit status: 0, 1 on an error (compile, link,\n"
            "a pixel outside the image or that no fragment reached, an unreadable file), 2 on a bad\n"
            "command line.");
  addRenderFileOption(*c, a->inputs);
  c->add_option("--pixel", a->pixelText, "the pixel to debug, in the PNG's coordinates (x right, y down\nfrom the top-left)")
      ->type_name("X,Y");
  c->add_option("--fragment", a->fragment, "which of the fragments at the pixel, in draw order (default:\nthe one you see)")
      ->type_name("N");
  c->add_option("--vertex", a->vertex, "debug the vertex shader for vertex N of the draw instead")->type_name("N");
  c->add_option("--draw", a->draw, "which draw of a scene or .shader_test (default 0)")->type_name("N");
  c->add_option("--script", a->scriptPath, "run the REPL commands in FILE (one a line) instead of a terminal")
      ->type_name("FILE");
  c->add_option("--trace", a->tracePath, "write the whole run as JSON (docs/debugging.md) and exit, no REPL")
      ->type_name("FILE.json");
  addRenderInputOptions(*c, a->inputs);
  return {c, [a] { return runDebug(*a); }};
}

}  // namespace pipette::cli
