// One [test] command of a piglit .shader_test file, parsed into its kind and arguments.
// Arguments are kept as numbers and words; parentheses, commas and trailing comments or
// semicolons are dropped, as shader_runner tolerates them.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace pipette::shader_test {

enum class CommandKind {
  DrawRect,        // draw rect [ortho] [tex] x y w h [tx ty tw th]
  DrawArrays,      // draw arrays [instanced] MODE first count [instances]
  Probe,           // probe [rect] rgb|rgba ..., relative probe ..., probe all ...
  Uniform,         // uniform TYPE NAME values...
  ClearColor,      // clear color r g b a
  ClearDepth,      // clear depth d
  Clear,           // clear
  Ortho,           // ortho [l r b t]
  Frustum,         // frustum l r b t n f
  Enable,          // enable CAP
  Disable,         // disable CAP
  ClipPlane,       // clip plane i a b c d
  ShadeModel,      // shade model flat|smooth
  Texture,         // texture KIND unit ...
  TexParameter,    // texparameter TARGET PARAM VALUE
  Tolerance,       // tolerance r g b a
  Color,           // color r g b a
  Hint,            // hint ... (accepted, no effect)
  LinkSuccess,     // link success
  LinkError,       // link error
  DepthFunc,       // depthfunc GL_LESS
  ProvokingVertex, // provoking vertex first|last
  Unsupported,     // a shader_runner command Pipette does not implement (the file is skipped)
};

struct ProbeSpec {
  bool all = false, rect = false, relative = false, warn = false;
  bool depth = false;          // probe depth x y d: expected[0] is the depth
  int channels = 4;            // 3 for rgb
  double x = 0, y = 0, w = 1, h = 1;  // pixels, or fractions when relative
  double expected[4] = {0, 0, 0, 1};
};

struct TestCommand {
  CommandKind kind = CommandKind::Clear;
  int line = 0;
  std::string text;                 // the line as written, for messages
  std::vector<std::string> words;   // words after the command's own words
  std::vector<double> numbers;      // numeric arguments
  bool ortho = false, tex = false, instanced = false;
  std::string mode;                 // draw arrays mode, shade model, texture kind, ...
  std::string typeName, name;       // uniform type and name
  std::vector<std::string> valueWords;  // uniform values as written (ints, uints, floats)
  // A uniform line with too few or too many values for its type: the message. The runner makes
  // it an error with its line, or with piglit's leniency (RunOptions::allowUnchecked) a warning,
  // the missing components 0 and the extra ones ignored, as shader_runner behaves.
  std::string countMismatch;
  ProbeSpec probe;
};

// Parses one [test] line (already stripped of comments). Returns the error message when
// the command is unknown or malformed.
std::optional<std::string> parseTestCommand(const std::string& line, int lineNumber,
                                            TestCommand* out);

}  // namespace pipette::shader_test
