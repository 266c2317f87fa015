// Partial credit in both directions, all-or-nothing thresholds, NaN, and dependencies.
#include <cmath>

#include <gtest/gtest.h>

#include "pipeline/grader/scoring.hpp"

namespace pipette::grader {
namespace {

TEST(Scoring, LowerIsBetterIsLinearBetweenTheThresholds) {
  Comparison c;  // tolerance: the fraction of differing pixels
  c.fullCredit = 0.01, c.noCredit = 0.11;
  EXPECT_DOUBLE_EQ(creditFor(c, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(creditFor(c, 0.01), 1.0);
  EXPECT_NEAR(creditFor(c, 0.06), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(creditFor(c, 0.11), 0.0);
  EXPECT_DOUBLE_EQ(creditFor(c, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(creditFor(c, NAN), 0.0);
}

TEST(Scoring, HigherIsBetterForSsim) {
  Comparison c;
  c.metric = MetricKind::Ssim, c.fullCredit = 0.95, c.noCredit = 0.75;
  EXPECT_DOUBLE_EQ(creditFor(c, 0.99), 1.0);
  EXPECT_NEAR(creditFor(c, 0.80), 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(creditFor(c, 0.5), 0.0);
}

TEST(Scoring, EqualThresholdsAreAllOrNothing) {
  Comparison c;
  c.metric = MetricKind::Flip, c.fullCredit = c.noCredit = 0.05;
  EXPECT_DOUBLE_EQ(creditFor(c, 0.05), 1.0);
  EXPECT_DOUBLE_EQ(creditFor(c, 0.0501), 0.0);
}

TEST(Scoring, OnlyFullCreditPassesAndPointsAreRounded) {
  TestOutcome o;
  o.maxScore = 3;
  applyCredit(o, 1.0 / 3.0);
  EXPECT_EQ(o.status, TestStatus::Failed);
  EXPECT_DOUBLE_EQ(o.score, 1.0);
  applyCredit(o, 1.0);
  EXPECT_EQ(o.status, TestStatus::Passed);
  EXPECT_DOUBLE_EQ(o.score, 3.0);
}

TEST(Scoring, ADependencyThatDidNotPassIsNamed) {
  TestSpec t;
  t.dependsOn = {"a", "b"};
  std::vector<TestOutcome> done(2);
  done[0].name = "a", done[0].status = TestStatus::Passed;
  done[1].name = "b", done[1].status = TestStatus::Failed;
  EXPECT_EQ(failedDependency(t, done), "b");
  done[1].status = TestStatus::Passed;
  EXPECT_EQ(failedDependency(t, done), std::nullopt);
  done[0].status = TestStatus::NotRun;
  EXPECT_EQ(failedDependency(t, done), "a");
}

TEST(Scoring, TotalsAddUp) {
  SubmissionResult r;
  r.tests.resize(2);
  r.tests[0].score = 1.5, r.tests[0].maxScore = 2;
  r.tests[1].score = 0.25, r.tests[1].maxScore = 3;
  totalUp(r);
  EXPECT_DOUBLE_EQ(r.score, 1.75);
  EXPECT_DOUBLE_EQ(r.maxScore, 5.0);
}

}  // namespace
}  // namespace pipette::grader
