// The per-submission loop.
#include "pipeline/grader/submission_grader.hpp"

#include <algorithm>
#include <filesystem>

#include "pipeline/grader/outcome_wire.hpp"
#include "pipeline/grader/sandbox.hpp"
#include "pipeline/grader/scoring.hpp"
#include "pipeline/grader/submission_files.hpp"
#include "pipeline/grader/test_runner.hpp"

namespace pipette::grader {
namespace {

TestOutcome notRun(const TestSpec& t, const std::string& why) {
  TestOutcome o;
  o.name = t.name, o.maxScore = t.points, o.visibility = t.visibility, o.tags = t.tags;
  o.metric = metricName(t.compare.metric);
  o.status = TestStatus::NotRun;
  o.summary = "not run: " + why;
  return o;
}

TestOutcome runContained(const TestSpec& t, const SubmissionFiles& files, const ReferenceImages& refs, const GradeOptions& options) {
  if (!options.sandbox) return runTest(t, files, refs);
  SandboxOutcome s = runSandboxed({t.limits.seconds, t.limits.memoryMb}, [&] { return outcomeToWire(runTest(t, files, refs)); });
  if (s.kind == SandboxOutcome::Kind::Finished) return outcomeFromWire(s.payload);
  TestOutcome o = notRun(t, "");
  o.status = TestStatus::Error;
  o.summary = "the test was stopped: it " + s.message;
  if (s.kind == SandboxOutcome::Kind::Crashed) o.summary = "the grader failed on this test (" + s.message + "); please tell the instructor";
  return o;
}

void addFormatErrors(SubmissionResult& r, const std::vector<std::string>& errors) {
  for (const std::string& e : errors)
    if (std::find(r.formatErrors.begin(), r.formatErrors.end(), e) == r.formatErrors.end()) r.formatErrors.push_back(e);
}

}  // namespace

SubmissionResult gradeSubmission(const Assignment& a, const ReferenceImages& refs, const std::string& dir, const GradeOptions& options) {
  SubmissionResult r;
  r.assignment = a.name.empty() ? std::filesystem::path(a.path).parent_path().filename().string() : a.name;
  r.submission = std::filesystem::path(dir).lexically_normal().filename().string();
  if (r.submission.empty()) r.submission = std::filesystem::path(dir).lexically_normal().parent_path().filename().string();
  SubmissionFiles files = readSubmissionFiles(a, dir);
  if (!files.complete()) {
    r.gradable = false;
    addFormatErrors(r, files.errors);
    for (const TestSpec& t : a.tests) r.tests.push_back(notRun(t, "the submission is incomplete"));
    totalUp(r);
    return r;
  }
  for (const TestSpec& t : a.tests) {
    if (std::optional<std::string> d = failedDependency(t, r.tests)) {
      r.tests.push_back(notRun(t, "needs '" + *d + "', which did not pass"));
      continue;
    }
    r.tests.push_back(runContained(t, files, refs, options));
    if (!r.tests.back().formatErrors.empty()) r.gradable = false, addFormatErrors(r, r.tests.back().formatErrors);
  }
  totalUp(r);
  return r;
}

}  // namespace pipette::grader
