// Scoring rules: the partial credit of a metric's value (full at one threshold, linear down to
// none at a second), dependencies (a test whose dependency did not pass scores nothing and
// does not run), and the submission's total.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "pipeline/grader/assignment.hpp"
#include "pipeline/grader/grade_result.hpp"

namespace pipette::grader {

// The share of the points, in [0, 1], for a metric value under `compare`'s thresholds.
// NaN scores nothing.
double creditFor(const Comparison& compare, double value);

// The name of the first dependency of `test` that did not pass, looking in `done` (the tests
// run so far, in order), or nullopt when all did.
std::optional<std::string> failedDependency(const TestSpec& test, const std::vector<TestOutcome>& done);

// Fills score and status from the credit: passed only with full credit.
void applyCredit(TestOutcome& outcome, double credit);

// Sums the tests into the submission's score and maximum.
void totalUp(SubmissionResult& result);

}  // namespace pipette::grader
