// The student's source as the REPL shows it: the line the run is on, with a marker, after each
// move, and `list`'s window of lines around it, breakpoints marked:
//     phong.frag:31 in main()
//  => 31      float diffuse = max(dot(n, l), 0.0);
#pragma once
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace pipette::debugger::repl {

// One line of the listing: "=> " on the current line, "b  " on a line with a breakpoint.
std::string formatSourceLine(uint32_t number, std::string_view text, bool current, bool breakpoint,
                             int numberWidth);

// Lines [first, last] of `lines` (1-based, clamped to the file).
std::string formatListing(const std::vector<std::string>& lines, uint32_t first, uint32_t last, uint32_t current,
                          const std::set<uint32_t>& breakpointLines);

// `list` keeps going where it stopped, as gdb's does: the window to show next.
class ListWindow {
 public:
  static constexpr uint32_t kLines = 10;
  // Around `line` (the current line, or the one the student asked for).
  void centre(uint32_t line, uint32_t fileLines);
  // The next window after the last one shown; `-` the one before it.
  void forward(uint32_t fileLines);
  void backward();
  uint32_t first() const { return first_; }
  uint32_t last() const { return last_; }
  bool empty() const { return first_ > last_; }

 private:
  uint32_t first_ = 1, last_ = 0;
};

}  // namespace pipette::debugger::repl
