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

// What a test that was stopped (or crashed the grader) scores.
TestOutcome stoppedOutcome(const TestSpec& t, const SandboxOutcome& s) {
  TestOutcome o = notRun(t, "");
  o.status = TestStatus::Error;
  o.summary = "the test was stopped: it " + s.message;
  if (s.kind == SandboxOutcome::Kind::Crashed) o.summary = "the grader failed on this test (" + s.message + "); please tell the instructor";
  return o;
}

// Test `i` as the child runs it: skipped when a dependency did not pass (judged on the tests
// run so far, which the child keeps in its own copy of `done`), else run.
TestOutcome runOrSkip(const Assignment& a, size_t i, const SubmissionFiles& files, const ReferenceImages& refs,
                      const std::vector<TestOutcome>& done) {
  const TestSpec& t = a.tests[i];
  if (std::optional<std::string> d = failedDependency(t, done)) return notRun(t, "needs '" + *d + "', which did not pass");
  return runTest(t, files, refs);
}

// Every test, in sandboxed children: one child runs them in order until a test is stopped,
// then the next child goes on after it.
void runAllTests(const Assignment& a, const SubmissionFiles& files, const ReferenceImages& refs, const GradeOptions& options,
                 std::vector<TestOutcome>& done) {
  if (!options.sandbox) {
    for (size_t i = 0; i < a.tests.size(); ++i) done.push_back(runOrSkip(a, i, files, refs, done));
    return;
  }
  auto limits = [&](size_t i) { return SandboxLimits{a.tests[i].limits.seconds, a.tests[i].limits.memoryMb}; };
  while (done.size() < a.tests.size()) {
    auto work = [&](size_t i) {
      done.push_back(runOrSkip(a, i, files, refs, done));  // the child's copy
      return outcomeToWire(done.back());
    };
    for (const SandboxOutcome& s : runSandboxedSteps(done.size(), a.tests.size(), limits, work))
      done.push_back(s.kind == SandboxOutcome::Kind::Finished ? outcomeFromWire(s.payload) : stoppedOutcome(a.tests[done.size()], s));
  }
}

void addFormatErrors(SubmissionResult& r, const std::vector<std::string>& errors) {
  for (const std::string& e : errors)
    if (std::find(r.formatErrors.begin(), r.formatErrors.end(), e) == r.formatErrors.end()) r.formatErrors.push_back(e);
}

}  // namespace

SubmissionResult gradeSubmission(const Assignment& a, const ReferenceImages& refs, const std::string& dir, const GradeOptions& options) {
  SubmissionResult r;
  r.assignment = a.name.empty() ? std::filesystem::path(a.path).parent_path().filename().string() : a.name;
  std::error_code ec;
  r.submission = std::filesystem::weakly_canonical(dir, ec).filename().string();  // "." and "sub/" by their names
  if (r.submission.empty()) r.submission = dir;
  SubmissionFiles files = readSubmissionFiles(a, dir);
  if (!files.complete()) {
    r.gradable = false;
    addFormatErrors(r, files.errors);
    for (const TestSpec& t : a.tests) r.tests.push_back(notRun(t, "the submission is incomplete"));
    totalUp(r);
    return r;
  }
  runAllTests(a, files, refs, options, r.tests);
  for (const TestOutcome& t : r.tests)
    if (!t.formatErrors.empty()) r.gradable = false, addFormatErrors(r, t.formatErrors);
  totalUp(r);
  return r;
}

}  // namespace pipette::grader
