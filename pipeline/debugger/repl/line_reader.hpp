// Where the REPL's commands come from: a terminal, with line editing and command history
// (Debian's libedit), or a script or a pipe, read line by line with no prompt, so that a
// scripted session prints only what the commands print.
#pragma once
#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pipette::debugger::repl {

class LineReader {
 public:
  virtual ~LineReader() = default;
  // The next line without its newline; nullopt at the end (Ctrl-D in a terminal).
  virtual std::optional<std::string> readLine(std::string_view prompt) = 0;
  // Whether a person is typing (then the REPL prompts and says how to get help).
  virtual bool interactive() const = 0;
};

// What Tab completes: the candidates for `word`, given the line before it ("" for the command
// word itself, "info " for a topic, "print " for a variable).
using Completer = std::function<std::vector<std::string>(std::string_view before, std::string_view word)>;

std::unique_ptr<LineReader> makeTerminalReader(Completer complete);  // libedit on the terminal
std::unique_ptr<LineReader> makeStreamReader(std::istream& in); // a script or a pipe

}  // namespace pipette::debugger::repl
