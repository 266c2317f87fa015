// The commands of the `pipette` tool, on CLI11. Each lives in its own <name>_command.cpp, whose
// add<Name>Command() adds the subcommand to the tool's CLI::App (name, description, options,
// so --help comes generated) and returns what runs it once the command line has parsed. A new
// command is its file, its declaration and its entry in kCommands below.
#pragma once
#include <charconv>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include <CLI/CLI.hpp>

namespace pipette::cli {

struct Command {
  CLI::App* subcommand = nullptr;
  // Runs the command on the parsed line: the exit status, 0 or 1 (an error in the user's
  // files, or a run that failed). A mistake in the line itself throws UsageError.
  std::function<int()> run;
};

// A mistake on the command line that a command finds itself (a value of the wrong form, files
// that do not go together). main prints "pipette <command>: <what()>" and a pointer to the
// command's --help, and exits 2, as for the mistakes CLI11 finds.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The stage a shader file's extension names when Pipette does not run that stage ("geometry"
// for .geom), or nullptr: such a file is refused by name instead of "cannot tell the stage".
inline const char* unsupportedStageOf(std::string_view path) {
  const std::string_view ext = path.substr(path.rfind('.') == std::string_view::npos ? path.size() : path.rfind('.'));
  static constexpr std::pair<std::string_view, const char*> kStages[] = {
      {".geom", "geometry"}, {".gs", "geometry"}, {".gsh", "geometry"}, {".tesc", "tessellation control"},
      {".tese", "tessellation evaluation"}, {".comp", "compute"}, {".cs", "compute"}, {".mesh", "mesh"},
      {".task", "task"}, {".rgen", "ray generation"}, {".rchit", "ray tracing"}, {".rmiss", "ray tracing"}};
  for (auto [extension, stage] : kStages)
    if (ext == extension) return stage;
  return nullptr;
}

inline std::string unsupportedStageMessage(const std::string& path, const char* stage) {
  return path + ": " + stage + " shaders are not supported; Pipette runs vertex and fragment shaders only";
}

Command addCompileCommand(CLI::App& app);     // compile_command.cpp
Command addRenderCommand(CLI::App& app);      // render_command.cpp
Command addShaderTestCommand(CLI::App& app);  // shader_test_command.cpp
Command addGradeCommand(CLI::App& app);       // grade_command.cpp
Command addDebugCommand(CLI::App& app);       // debug_command.cpp
Command addDapCommand(CLI::App& app);         // dap_command.cpp

// Every command, in the order `pipette --help` lists them.
inline constexpr Command (*kCommands[])(CLI::App&) = {addCompileCommand, addRenderCommand, addDebugCommand,
                                                      addDapCommand, addShaderTestCommand, addGradeCommand};

// A command-line number: the whole text, in the C locale's notation ("1.5", "-2", "1e3").
inline bool parseNumber(std::string_view text, double& out) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  // from_chars reads "nan" and "inf"; no option of Pipette's means either.
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

// A whole number from `min` to `max` (a thread or job count), else nothing.
inline std::optional<unsigned> parseCount(std::string_view text, unsigned min, unsigned max) {
  double n = 0;
  if (!parseNumber(text, n) || n < min || n > max || n != double(unsigned(n))) return std::nullopt;
  return unsigned(n);
}

}  // namespace pipette::cli
