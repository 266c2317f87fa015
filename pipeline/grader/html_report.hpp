// The HTML report of graded submissions: one self-contained page (images embedded as data
// URLs, no scripts, no outside requests), a summary table, then one section per test with
// its feedback and the expected, actual and difference images side by side.
#pragma once
#include <string>
#include <vector>

#include "pipeline/grader/grade_result.hpp"
#include "pipeline/grader/output_formats.hpp"

namespace pipette::grader {

std::string htmlReport(const SubmissionResult& result, const OutputOptions& options);

}  // namespace pipette::grader
