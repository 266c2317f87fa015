// Names of the test statuses.
#include "pipeline/grader/grade_result.hpp"

namespace pipette::grader {

const char* testStatusName(TestStatus s) {
  switch (s) {
    case TestStatus::Passed: return "passed";
    case TestStatus::Failed: return "failed";
    case TestStatus::Error: return "error";
    case TestStatus::NotRun: return "not_run";
  }
  return "not_run";
}

}  // namespace pipette::grader
