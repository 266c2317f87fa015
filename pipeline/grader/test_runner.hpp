// One test of one submission, start to end: run what the test names (compile check, scene,
// .shader_test) with the submission's files, judge the output and fill the TestOutcome with
// the points, the feedback and the explanation. Runs inside the sandbox (submission_grader).
#pragma once
#include "pipeline/grader/assignment.hpp"
#include "pipeline/grader/grade_result.hpp"
#include "pipeline/grader/reference_images.hpp"
#include "pipeline/grader/submission_files.hpp"

namespace pipette::grader {

TestOutcome runTest(const TestSpec& test, const SubmissionFiles& files, const ReferenceImages& references);

// A .shader_test's `[vertex shader file]` / `[fragment shader file]` sections (piglit's form:
// the next line names the file) replaced by `[vertex shader]` / `[fragment shader]` with that
// file's text from `files`. `originalLine[i]` is the line of the instructor's file that line
// i + 1 of the result came from (0 inside an inserted file), so messages keep its numbers.
struct SubstitutedShaderTest {
  std::string text;
  std::vector<int> originalLine;
};
SubstitutedShaderTest substituteShaderFiles(const std::string& shaderTest, const std::map<std::string, std::string>& files);

}  // namespace pipette::grader
