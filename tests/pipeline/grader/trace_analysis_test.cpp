// Reading traces: the first NaN, the first differing variable matched by name and by
// occurrence, and the guesses at a cause.
#include <gtest/gtest.h>

#include "pipeline/grader/trace_analysis.hpp"

namespace pipette::grader {
namespace {

TraceStep step(int line, const std::string& var, const std::string& value, bool nan = false) {
  return {"phong.frag", line, var, value, nan};
}

TEST(TraceAnalysis, NamesTheFirstDifferingVariableAndGuessesWhy) {
  std::vector<TraceStep> reference = {step(16, "normal", "vec3(0, 0.6, 0.8)"), step(19, "halfway", "vec3(0.38, 0.67, 0.64)")};
  std::vector<TraceStep> student = {step(16, "normal", "vec3(0, 0.6, 0.8)"), step(23, "halfway", "vec3(0.76, 1.34, 1.28)")};
  EXPECT_EQ(describeFirstDifference(student, reference),
            "`halfway` differs at phong.frag:23: expected vec3(0.38, 0.67, 0.64), got vec3(0.76, 1.34, 1.28): not normalized?");
  EXPECT_EQ(describeFirstDifference(reference, reference), "");
}

TEST(TraceAnalysis, MatchesTheNthAssignmentOfAName) {
  std::vector<TraceStep> reference = {step(1, "c", "0.5"), step(2, "c", "0.75")};
  std::vector<TraceStep> student = {step(1, "c", "0.5"), step(2, "c", "0.9")};
  EXPECT_EQ(describeFirstDifference(student, reference), "`c` differs at phong.frag:2: expected 0.75, got 0.9");
}

TEST(TraceAnalysis, FindsTheFirstNan) {
  std::vector<TraceStep> t = {step(3, "d", "0.5"), step(4, "s", "NaN", true), step(5, "c", "NaN", true)};
  EXPECT_EQ(describeFirstNan(t), "phong.frag:4: `s` is NaN (the first NaN in the trace)");
}

TEST(TraceAnalysis, GuessesCommonMistakes) {
  EXPECT_EQ(guessCause({0, 0.6, 0.8}, {0, -0.6, -0.8}), "negated?");
  EXPECT_EQ(guessCause({0.2, 0.4}, {0.4, 0.8}), "scaled by 2.00?");
  EXPECT_EQ(guessCause({0.1, 0.2, 0.3}, {0.3, 0.2, 0.1}), "components swapped?");
  EXPECT_EQ(guessCause({0.1, 0.2}, {0.5, 0.1}), "");
  EXPECT_EQ(parseGlslValue("vec3(0.5, -1, 2e-3)"), (std::vector<double>{0.5, -1, 0.002}));
}

}  // namespace
}  // namespace pipette::grader
