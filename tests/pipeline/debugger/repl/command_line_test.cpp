// The REPL's command words resolve as gdb's do (short forms, unique prefixes), mistakes get a
// did-you-mean, and `break`'s location and condition come apart.
#include "pipeline/debugger/repl/command_line.hpp"

#include <gtest/gtest.h>

namespace pipette::debugger::repl {
namespace {

CommandId idOf(std::string_view line) {
  ParsedLine p = parseLine(line);
  EXPECT_NE(p.command, nullptr) << line << ": " << p.error;
  return p.command ? p.command->id : CommandId::Help;
}

TEST(ReplCommandLine, ShortFormsAreGdbs) {
  EXPECT_EQ(idOf("s"), CommandId::Step);
  EXPECT_EQ(idOf("n"), CommandId::Next);
  EXPECT_EQ(idOf("c"), CommandId::Continue);
  EXPECT_EQ(idOf("p x"), CommandId::Print);
  EXPECT_EQ(idOf("bt"), CommandId::Backtrace);
  EXPECT_EQ(idOf("b 14"), CommandId::Break);
  EXPECT_EQ(idOf("d"), CommandId::Delete);
  EXPECT_EQ(idOf("q"), CommandId::Quit);
  EXPECT_EQ(idOf("rc"), CommandId::ReverseContinue);
  EXPECT_EQ(idOf("reverse-step"), CommandId::Back);
  EXPECT_EQ(idOf("where"), CommandId::Backtrace);
}

TEST(ReplCommandLine, UniquePrefixesResolve) {
  EXPECT_EQ(idOf("fin"), CommandId::Finish);
  EXPECT_EQ(idOf("cont"), CommandId::Continue);
  EXPECT_EQ(idOf("hist v"), CommandId::History);
  EXPECT_EQ(idOf("reverse-c"), CommandId::ReverseContinue);
}

TEST(ReplCommandLine, AmbiguousPrefixNamesTheCandidates) {
  ParsedLine p = parseLine("reverse");
  EXPECT_EQ(p.command, nullptr);
  EXPECT_NE(p.error.find("ambiguous command 'reverse'"), std::string::npos) << p.error;
  EXPECT_NE(p.error.find("reverse-continue"), std::string::npos) << p.error;
  EXPECT_NE(p.error.find("reverse-finish"), std::string::npos) << p.error;
}

TEST(ReplCommandLine, UnknownCommandSuggestsTheClosest) {
  ParsedLine p = parseLine("stpe");
  EXPECT_EQ(p.command, nullptr);
  EXPECT_EQ(p.error, "unknown command 'stpe'; did you mean 'step'? ('help' lists the commands)");
  Lookup<InfoSpec> topic = lookupInfoTopic("locls");
  EXPECT_EQ(topic.spec, nullptr);
  EXPECT_NE(topic.error.find("did you mean 'locals'?"), std::string::npos) << topic.error;
}

TEST(ReplCommandLine, ArgumentIsTheTrimmedRest) {
  ParsedLine p = parseLine("  print   dot(n, l)  ");
  ASSERT_NE(p.command, nullptr);
  EXPECT_EQ(p.argument, "dot(n, l)");
  EXPECT_EQ(parseLine("p(x)").argument, "(x)");
  EXPECT_TRUE(parseLine("   ").empty);
  EXPECT_FALSE(parseLine("# a comment").empty);
  EXPECT_EQ(parseLine("# a comment").command, nullptr);
  EXPECT_TRUE(parseLine("# a comment").error.empty());
}

TEST(ReplCommandLine, InfoTopics) {
  EXPECT_EQ(lookupInfoTopic("locals").spec->topic, InfoTopic::Locals);
  EXPECT_EQ(lookupInfoTopic("l").spec->topic, InfoTopic::Locals);
  EXPECT_EQ(lookupInfoTopic("unif").spec->topic, InfoTopic::Uniforms);
  EXPECT_EQ(lookupInfoTopic("quad").spec->topic, InfoTopic::Quad);
  EXPECT_EQ(lookupInfoTopic("nan").spec->topic, InfoTopic::Nan);
  EXPECT_EQ(lookupInfoTopic("b").spec->topic, InfoTopic::Breakpoints);
}

TEST(ReplCommandLine, BreakpointLocationsAndConditions) {
  BreakpointParse b = parseBreakpoint("14");
  ASSERT_TRUE(b.request) << b.error;
  EXPECT_EQ(b.request->line, 14u);
  EXPECT_EQ(b.request->file, "");
  EXPECT_EQ(b.request->condition, "");

  b = parseBreakpoint("phong.frag:31 if diffuse > 0.5");
  ASSERT_TRUE(b.request) << b.error;
  EXPECT_EQ(b.request->file, "phong.frag");
  EXPECT_EQ(b.request->line, 31u);
  EXPECT_EQ(b.request->condition, "diffuse > 0.5");

  b = parseBreakpoint("9 if(i == 3)");
  ASSERT_TRUE(b.request) << b.error;
  EXPECT_EQ(b.request->condition, "(i == 3)");

  b = parseBreakpoint("");  // the current line
  ASSERT_TRUE(b.request);
  EXPECT_EQ(b.request->line, 0u);

  EXPECT_FALSE(parseBreakpoint("main").request);
  EXPECT_NE(parseBreakpoint("main").error.find("break takes a line number"), std::string::npos);
  EXPECT_FALSE(parseBreakpoint("14 if").request);
  EXPECT_FALSE(parseBreakpoint("0").request);
}

TEST(ReplCommandLine, NumbersForDelete) {
  std::string error;
  auto n = parseNumbers(" 1  3 ", error);
  ASSERT_TRUE(n);
  EXPECT_EQ(*n, (std::vector<uint32_t>{1, 3}));
  EXPECT_FALSE(parseNumbers("1 x", error));
  EXPECT_EQ(error, "'x' is not a number");
}

}  // namespace
}  // namespace pipette::debugger::repl
