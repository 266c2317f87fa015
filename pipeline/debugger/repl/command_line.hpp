// One typed line taken apart: the command word resolved through the command table, and what
// follows it; and the arguments of the commands that take more than an expression
// (`break [FILE:]LINE [if EXPR]`, `delete [N...]`, `list [LINE|-]`, `lane [N]`).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/debugger/repl/command_table.hpp"

namespace pipette::debugger::repl {

struct ParsedLine {
  const CommandSpec* command = nullptr;  // null: empty line, or an error
  std::string argument;                  // the rest of the line, trimmed
  std::string error;
  bool empty = false;  // nothing typed (gdb repeats the last step then)
};
ParsedLine parseLine(std::string_view line);

struct BreakpointRequest {
  std::string file;       // "" = the file of the current line (else the main source)
  uint32_t line = 0;      // 0 = the current line
  std::string condition;  // "" = always
};
struct BreakpointParse {
  std::optional<BreakpointRequest> request;
  std::string error;
};
BreakpointParse parseBreakpoint(std::string_view argument);

// `delete 1 3`: the numbers, or nullopt when one of them is not a number (error set).
std::optional<std::vector<uint32_t>> parseNumbers(std::string_view argument, std::string& error);

std::string_view trim(std::string_view text);

}  // namespace pipette::debugger::repl
