// Partial credit and dependencies.
#include "pipeline/grader/scoring.hpp"

#include <algorithm>
#include <cmath>

namespace pipette::grader {

double creditFor(const Comparison& c, double value) {
  if (std::isnan(value)) return 0.0;
  const bool higher = c.higherIsBetter();
  const bool full = higher ? value >= c.fullCredit : value <= c.fullCredit;
  if (full) return 1.0;
  const bool none = higher ? value <= c.noCredit : value >= c.noCredit;
  if (none || c.noCredit == c.fullCredit) return 0.0;
  // Linear between the two thresholds; both orders reduce to the same ratio.
  return std::clamp((value - c.noCredit) / (c.fullCredit - c.noCredit), 0.0, 1.0);
}

std::optional<std::string> failedDependency(const TestSpec& test, const std::vector<TestOutcome>& done) {
  for (const std::string& d : test.dependsOn) {
    auto it = std::find_if(done.begin(), done.end(), [&](const TestOutcome& o) { return o.name == d; });
    if (it == done.end() || it->status != TestStatus::Passed) return d;
  }
  return std::nullopt;
}

void applyCredit(TestOutcome& outcome, double credit) {
  // Points are kept to 1/1000 so that every format prints the same total.
  outcome.score = std::round(outcome.maxScore * credit * 1000.0) / 1000.0;
  outcome.status = credit >= 1.0 ? TestStatus::Passed : TestStatus::Failed;
}

void totalUp(SubmissionResult& result) {
  result.score = result.maxScore = 0;
  for (const TestOutcome& t : result.tests) result.score += t.score, result.maxScore += t.maxScore;
  result.score = std::round(result.score * 1000.0) / 1000.0;
}

}  // namespace pipette::grader
