// Grading one submission: read and vet its files, then run each test in order in its own
// sandbox under the test's limits, skipping (with zero points) those whose dependency did
// not pass, and total up. A limit that is hit, or a crash, is that test's feedback; the
// other tests and other submissions go on.
#pragma once
#include <string>

#include "pipeline/grader/assignment.hpp"
#include "pipeline/grader/grade_result.hpp"
#include "pipeline/grader/reference_images.hpp"

namespace pipette::grader {

struct GradeOptions {
  bool sandbox = true;  // each test in a forked child (off only for debugging the grader)
};

SubmissionResult gradeSubmission(const Assignment& assignment, const ReferenceImages& references, const std::string& dir,
                                 const GradeOptions& options = {});

}  // namespace pipette::grader
