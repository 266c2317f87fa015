// A Capture: everything one debug run found out about the chosen invocation — the Recording
// of its whole execution (interpreter/debug/recording.hpp), the fragments that reached the
// pixel, gl_FragCoord, the student's source text, and what the renderer wrote there. The
// REPL, the DAP server and --trace all read it; DebugTarget (debug_target.hpp) makes it.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "frontend/source_map.hpp"
#include "interpreter/debug/recording.hpp"
#include "pipeline/draw_capture.hpp"

namespace pipette::debugger {

namespace dbg = pipette::interp::debug;

enum class Stage : uint8_t { Fragment, Vertex };

// The pixel chosen, in the coordinates of the written PNG (x right, y down, origin top-left).
struct PixelCoord {
  uint32_t x = 0, y = 0;
};

// A variable with the value it has somewhere (a scope, the inputs, the final outputs).
struct NamedValue {
  std::string name;       // as the student wrote it; "t@19" for a shadowed t declared on line 19
  uint32_t variable = 0;  // index into the module's DebugInfo::variables
  dbg::Value value;
  bool shadowed = false;  // an inner variable of the same name is the one the plain name means
  bool defined = true;    // false: nothing had written it yet (its words are meaningless)
};

// What the renderer stored at the pixel for the chosen fragment.
struct Written {
  enum class Kind : uint8_t { Color, Discarded, DepthFailed, Vertex } kind = Kind::Color;
  // Color: colour target 0 at the pixel after the whole run (the PNG's pixel, as floats;
  // 8-bit targets give b/255). For a fragment that passed but a later one covered, the
  // colour right after it was merged. Vertex: the clip-space gl_Position in its record.
  glm::vec4 color{0.0f};
};

struct Capture {
  Stage stage = Stage::Fragment;
  // Fragment: the pixel (PNG coordinates), its gl_FragCoord (x + 0.5, height - 1 - y + 0.5,
  // the fragment's depth, 1/w), every fragment that reached it in draw order, and which one
  // is recorded.
  PixelCoord pixel;
  glm::vec4 fragCoord{0.0f};
  uint32_t width = 0, height = 0;  // of the image
  std::vector<pipeline::PixelFragment> fragments;
  uint32_t chosenFragment = 0;     // index into fragments
  // Vertex: which vertex of which draw.
  uint32_t vertex = 0, draw = 0;

  dbg::Recording recording;
  Written written;
  // The student's files as they wrote them (Module::sourceFiles order), split into lines
  // (sourceLines[file][line - 1]), and how the compiled text's lines map to them.
  std::vector<std::vector<std::string>> sourceLines;
  frontend::SourceMap sourceMap;
  // The legacy gl_ names the frontend lowered (gl_FragColor is compiled as pipette_FragColor):
  // the values are shown under the student's gl_ name.
  std::vector<std::string> legacyNames;
  std::string studentName(const std::string& compiledName) const;

  const dbg::LaneRecording& lane() const { return recording.lane(); }
  const interp::Module& module() const { return *recording.module; }

  // Values of the chosen lane, by role: the inputs and uniforms when the run began, the
  // outputs when it ended (by construction the words the batch wrote).
  std::vector<NamedValue> inputs() const;
  std::vector<NamedValue> uniforms() const;
  std::vector<NamedValue> outputs() const;
  // "main.frag:14" style location of a Module::lines index, the line's text ("" if unknown).
  std::string fileOf(uint32_t line) const;
  uint32_t lineNumberOf(uint32_t line) const;
  std::string sourceText(uint32_t file, uint32_t lineNumber) const;
};

}  // namespace pipette::debugger
