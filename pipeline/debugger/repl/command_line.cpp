// Taking a typed line apart. `break` follows gdb: `break 14`, `break phong.frag:14`,
// `break 14 if i == 3`, and `break` alone for the current line.
#include "pipeline/debugger/repl/command_line.hpp"

#include <cctype>
#include <charconv>

namespace pipette::debugger::repl {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t'; }

std::optional<uint32_t> parseWhole(std::string_view text) {
  uint32_t n = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return n;
}

// The `if` that starts a condition: a whole word, after the location.
size_t findIf(std::string_view text) {
  for (size_t at = text.find("if"); at != std::string_view::npos; at = text.find("if", at + 1)) {
    bool startsWord = at == 0 || isSpace(text[at - 1]);
    bool endsWord = at + 2 == text.size() || isSpace(text[at + 2]) || text[at + 2] == '(';
    if (startsWord && endsWord) return at;
  }
  return std::string_view::npos;
}

}  // namespace

std::string_view trim(std::string_view text) {
  while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && (isSpace(text.back()) || text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
  return text;
}

ParsedLine parseLine(std::string_view line) {
  ParsedLine parsed;
  line = trim(line);
  if (line.empty() || line.front() == '#') {  // '#' starts a comment in a script
    parsed.empty = line.empty();
    return parsed;
  }
  // The command word ends at a space, or at '/' or '(' for gdb's `p/x`-like spellings and `p(x)`.
  size_t end = 0;
  while (end < line.size() && !isSpace(line[end]) && line[end] != '(') ++end;
  Lookup<CommandSpec> found = lookupCommand(line.substr(0, end));
  if (!found.spec) {
    parsed.error = found.error;
    return parsed;
  }
  parsed.command = found.spec;
  parsed.argument = std::string(trim(line.substr(end)));
  return parsed;
}

BreakpointParse parseBreakpoint(std::string_view argument) {
  BreakpointParse result;
  BreakpointRequest request;
  argument = trim(argument);
  size_t ifAt = findIf(argument);
  std::string_view location = trim(argument.substr(0, ifAt));
  if (ifAt != std::string_view::npos) {
    request.condition = std::string(trim(argument.substr(ifAt + 2)));
    if (request.condition.empty()) {
      result.error = "'if' needs a condition after it, like: break 14 if i == 3";
      return result;
    }
  }
  if (!location.empty()) {
    size_t colon = location.rfind(':');
    std::string_view lineText = colon == std::string_view::npos ? location : location.substr(colon + 1);
    if (colon != std::string_view::npos) request.file = std::string(location.substr(0, colon));
    std::optional<uint32_t> line = parseWhole(lineText);
    if (!line || *line == 0) {
      result.error = "break takes a line number, like 'break 14' or 'break phong.frag:14' (got '" +
                     std::string(location) + "')";
      return result;
    }
    request.line = *line;
  }
  result.request = request;
  return result;
}

std::optional<std::vector<uint32_t>> parseNumbers(std::string_view argument, std::string& error) {
  std::vector<uint32_t> numbers;
  argument = trim(argument);
  while (!argument.empty()) {
    size_t end = 0;
    while (end < argument.size() && !isSpace(argument[end])) ++end;
    std::optional<uint32_t> n = parseWhole(argument.substr(0, end));
    if (!n) {
      error = "'" + std::string(argument.substr(0, end)) + "' is not a number";
      return std::nullopt;
    }
    numbers.push_back(*n);
    argument = trim(argument.substr(end));
  }
  return numbers;
}

}  // namespace pipette::debugger::repl
