// The terminal REPL of `pipette debug`: reads commands (gdb's names and short forms) from a
// LineReader, runs them on a DebugSession, and prints what a student needs to see: the line
// the run is on with its source after each move, values as GLSL writes them, the diagnoses.
// Everything goes to one stream, in order, so a scripted session's output is deterministic.
#pragma once
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>

#include "pipeline/debugger/debug_session.hpp"
#include "pipeline/debugger/repl/command_line.hpp"
#include "pipeline/debugger/repl/line_reader.hpp"
#include "pipeline/debugger/repl/source_view.hpp"

namespace pipette::debugger::repl {

class Repl {
 public:
  Repl(DebugSession& session, std::ostream& out) : session_(session), out_(out) {}

  // The introduction (the pixel's fragments, where the run starts), then commands until `quit`
  // or the end of the input. 0; 1 when a command of a script (not a terminal) failed.
  int run(LineReader& reader);
  // One typed line; false when it asks to quit. `interactive`: an empty line repeats the last
  // command that moved (gdb does so at a terminal, not in a script).
  bool execute(std::string_view line, bool interactive);
  // What Tab offers after `before`: command names, info topics, or the names in scope.
  std::vector<std::string> completions(std::string_view before) const;

 private:
  bool dispatch(const ParsedLine& line);
  // Moving (repl_motion.cpp).
  void move(CommandId id);
  void showStop(const StopEvent& event);
  void showLocation(bool withHeader);
  void showEnd();
  void restart();
  // Breakpoints (repl_breakpoints.cpp).
  void addBreakpoint(std::string_view argument);
  void deleteBreakpoints(std::string_view argument);
  void listBreakpoints();
  // Looking (repl_inspect.cpp).
  void print(std::string_view expression);
  void info(std::string_view topic);
  void showScope(ScopeKind kind, std::string_view empty);
  void backtrace();
  void list(std::string_view argument);
  void history(std::string_view name);
  void lane(std::string_view argument);
  void showQuad();
  void showDiagnoses(const std::vector<std::string>& lines, std::string_view none);
  void showLineCounts();
  // help.cpp
  void help(std::string_view topic);

  std::string pathOf(uint32_t file) const;  // a Module::sourceFiles index as the student named it
  void fail(const std::string& message);  // a command that could not do what was asked

  DebugSession& session_;
  std::ostream& out_;
  std::string lastMove_;          // the last moving command, which an empty line repeats
  std::string shownFunction_;     // the function of the last location shown (a header when it changes)
  uint32_t shownDepth_ = ~0u;
  ListWindow listWindow_;
  bool listGoesOn_ = false;       // `list` again continues where the last one stopped
  uint32_t listFile_ = 0;
  bool failed_ = false;
};

}  // namespace pipette::debugger::repl
