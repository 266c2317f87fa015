// Running one piglit .shader_test file on Pipette: parse, check [require], build the
// program, execute the [test] commands against a framebuffer, and give one result — pass,
// fail (every failed probe), skip (the unmet requirement) or error (compile, link, runtime).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pipeline/draw_capture.hpp"
#include "pipeline/framebuffer.hpp"
#include "pipeline/program.hpp"

namespace pipette::shader_test {

enum class TestStatus { Pass, Fail, Skip, Error };

// "pass", "fail", "skip", "error".
const char* statusName(TestStatus status);

struct TestResult {
  std::string path;
  TestStatus status = TestStatus::Pass;
  std::string message;                 // skip reason, error text, or the first failure
  std::vector<std::string> failures;   // every failed probe and failing command, with its line
  std::string diagnostics;             // compiler/linker output (errors and warnings)
  double seconds = 0;
  std::shared_ptr<pipeline::Framebuffer> framebuffer;  // the final image, when asked for
  std::shared_ptr<const pipeline::ShaderProgram> program;  // the linked program, when asked for
};

struct RunOptions {
  bool keepFramebuffer = false;
  // Per shader invocation; piglit's shaders are small, and a runaway loop must end quickly.
  uint64_t instructionBudget = 250'000;
  bool keepProgram = false;
  // A debug run (draw_capture.hpp): every draw command reports to it. Null: none.
  pipeline::DrawCapture* capture = nullptr;
};

TestResult runShaderTestFile(const std::string& path, const RunOptions& options = {});
TestResult runShaderTestText(const std::string& path, const std::string& text, const RunOptions& options = {});

}  // namespace pipette::shader_test
