// The source listing marks the current line and the breakpoints, lines its numbers up, and
// `list` walks forward and back through the file in windows of ten as gdb's does.
#include "pipeline/debugger/repl/source_view.hpp"

#include <gtest/gtest.h>

namespace pipette::debugger::repl {
namespace {

std::vector<std::string> numberedLines(uint32_t n) {
  std::vector<std::string> lines;
  for (uint32_t i = 1; i <= n; ++i) lines.push_back("line" + std::to_string(i));
  return lines;
}

TEST(ReplSourceView, MarkersAndAlignment) {
  std::vector<std::string> lines = numberedLines(12);
  lines[9] = "\tx = 1;";
  std::string out = formatListing(lines, 8, 11, 10, {9});
  EXPECT_EQ(out,
            "    8  line8\n"
            "b   9  line9\n"
            "=> 10      x = 1;\n"
            "   11  line11\n");
}

TEST(ReplSourceView, ListWindowWalksTheFile) {
  ListWindow w;
  w.centre(14, 30);
  EXPECT_EQ(w.first(), 9u);
  EXPECT_EQ(w.last(), 18u);
  w.forward(30);
  EXPECT_EQ(w.first(), 19u);
  EXPECT_EQ(w.last(), 28u);
  w.forward(30);
  EXPECT_EQ(w.first(), 29u);
  EXPECT_EQ(w.last(), 30u);
  w.forward(30);
  EXPECT_TRUE(w.empty());  // past the end: nothing more to show
  w.centre(2, 30);
  EXPECT_EQ(w.first(), 1u);
  EXPECT_EQ(w.last(), 10u);
  w.backward();
  EXPECT_TRUE(w.empty());  // before the start
}

}  // namespace
}  // namespace pipette::debugger::repl
