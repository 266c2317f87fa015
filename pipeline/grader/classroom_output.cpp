// GitHub Classroom's autograding result (what a runner step of the current actions hands to
// the grading reporter, base64-encoded in its `result` output): {version: 1, status:
// pass|fail|error, max_score, tests[{name, status, score, message, test_code, filename,
// line_no, duration}]}. The reporter sums the tests' scores, so partial credit carries over.
// Classroom shows no images; durations are 0 so that the bytes do not depend on the machine.
#include "pipeline/grader/output_formats.hpp"

namespace pipette::grader {

nlohmann::ordered_json toClassroom(const SubmissionResult& r, const OutputOptions& o) {
  using Json = nlohmann::ordered_json;
  Json tests = Json::array();
  bool allPassed = true;
  for (const TestOutcome& full : r.tests) {
    TestOutcome t = visibleOutcome(full, o);
    allPassed = allPassed && t.status == TestStatus::Passed;
    const char* status = t.status == TestStatus::Passed ? "pass" : t.status == TestStatus::Error ? "error" : "fail";
    tests.push_back({{"name", t.name}, {"status", status}, {"score", t.score}, {"message", feedbackText(t)},
                     {"test_code", "pipette grade: " + t.name}, {"filename", ""}, {"line_no", 0}, {"duration", 0}});
  }
  const char* status = !r.gradable ? "error" : allPassed ? "pass" : "fail";
  return {{"version", 1}, {"status", status}, {"max_score", r.maxScore}, {"tests", tests}};
}

}  // namespace pipette::grader
