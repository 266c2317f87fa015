// Printing source lines with their numbers and markers, and `list`'s moving window.
#include "pipeline/debugger/repl/source_view.hpp"

#include <algorithm>

namespace pipette::debugger::repl {

std::string formatSourceLine(uint32_t number, std::string_view text, bool current, bool breakpoint,
                             int numberWidth) {
  std::string out = current ? "=> " : breakpoint ? "b  " : "   ";
  std::string n = std::to_string(number);
  out.append(size_t(std::max(0, numberWidth - int(n.size()))), ' ');
  out += n;
  out += "  ";
  // Tabs as four spaces, so the listing lines up whatever the terminal's tab stops.
  for (char c : text) {
    if (c == '\t') out += "    ";
    else out += c;
  }
  out += '\n';
  return out;
}

std::string formatListing(const std::vector<std::string>& lines, uint32_t first, uint32_t last, uint32_t current,
                          const std::set<uint32_t>& breakpointLines) {
  std::string out;
  last = std::min<uint32_t>(last, uint32_t(lines.size()));
  int width = int(std::to_string(last).size());
  for (uint32_t n = std::max<uint32_t>(first, 1); n <= last; ++n)
    out += formatSourceLine(n, lines[n - 1], n == current, breakpointLines.count(n) != 0, width);
  return out;
}

void ListWindow::centre(uint32_t line, uint32_t fileLines) {
  // gdb puts the line sixth of ten: five before, four after.
  first_ = line > kLines / 2 ? line - kLines / 2 : 1;
  last_ = std::min(first_ + kLines - 1, fileLines);
}

void ListWindow::forward(uint32_t fileLines) {
  first_ = last_ + 1;
  last_ = std::min(first_ + kLines - 1, fileLines);
}

void ListWindow::backward() {
  uint32_t end = first_ > 1 ? first_ - 1 : 0;
  first_ = end > kLines ? end - kLines + 1 : 1;
  last_ = end;
}

}  // namespace pipette::debugger::repl
