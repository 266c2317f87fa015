// runShaderTest*: the per-file flow and its guard rails — a parse error, an unmet
// requirement, a build failure or an exception thrown anywhere below all become a result.
#include "pipeline/shader_test/shader_test_runner.hpp"

#include <chrono>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline/shader_test/requirements.hpp"
#include "pipeline/shader_test/test_run.hpp"

namespace pipette::shader_test {

const char* statusName(TestStatus status) {
  switch (status) {
    case TestStatus::Pass: return "pass";
    case TestStatus::Fail: return "fail";
    case TestStatus::Skip: return "skip";
    case TestStatus::Error: return "error";
  }
  return "error";
}

namespace {

// Whether any [test] command checks a result: a probe, or `link success` / `link error`.
bool checksSomething(const ShaderTestFile& file) {
  for (const TestCommand& c : file.commands)
    if (c.kind == CommandKind::Probe || c.kind == CommandKind::LinkSuccess || c.kind == CommandKind::LinkError)
      return true;
  return false;
}

// The first [test] line whose uniform has the wrong number of values.
int firstMismatchLine(const ShaderTestFile& file) {
  for (const TestCommand& c : file.commands)
    if (!c.countMismatch.empty()) return c.line;
  return 0;
}

// Uniform lines with the wrong number of values: the first one's message (an error), or, with
// piglit's leniency, none and a warning for each.
std::optional<std::string> countMismatches(const ShaderTestFile& file, const RunOptions& options, TestResult& result) {
  for (const TestCommand& c : file.commands) {
    if (c.countMismatch.empty()) continue;
    if (!options.allowUnchecked) return c.countMismatch;
    result.warnings.push_back("line " + std::to_string(c.line) + ": " + c.countMismatch +
                              " (as piglit does, a missing component is 0 and an extra one is ignored)");
  }
  return std::nullopt;
}

void runParsed(const ShaderTestFile& file, const RunOptions& options, TestResult& result) {
  // (Denormals are flushed while shaders run by interp::Batch itself, as on GPUs.)
  if (file.shaders.empty() && file.commands.empty() && file.unsupportedSections.empty()) {
    // An empty file (or one with only [require]) would pass having run nothing, and an
    // autograder would count that as success.
    result.status = TestStatus::Error;
    result.message = "nothing to run: no [vertex shader] or [fragment shader] section and no [test] commands";
    return;
  }
  if (std::optional<std::string> reason = unmetRequirement(file)) {
    result.status = TestStatus::Skip;
    result.message = *reason;
    return;
  }
  // A file whose [test] checks nothing would pass whatever the shaders draw. piglit passes it
  // (its "does not crash" tests); here that takes --allow-unchecked, and comes with a warning.
  // (A compile error still says what it is.)
  TestRun run(file, options, result);
  if (run.buildProgram()) run.runCommands();
  run.finish();
  if (result.status != TestStatus::Pass || checksSomething(file)) return;
  const std::string unchecked = "nothing in [test] checks the result (no probe, no 'link success' or 'link error')";
  if (options.allowUnchecked) {
    result.warnings.push_back(unchecked + ": it passes because the shaders compile, link and run");
  } else {
    result.status = TestStatus::Error;
    result.message = unchecked + ", so it would pass whatever the shaders draw (--allow-unchecked passes it, as piglit does)";
  }
}

}  // namespace

TestResult runShaderTestText(const std::string& path, const std::string& text, const RunOptions& options) {
  auto start = std::chrono::steady_clock::now();
  TestResult result;
  result.path = path;
  try {
    ParseResult parsed = parseShaderTest(path, text);
    std::optional<std::string> skip = parsed.file ? unmetRequirement(*parsed.file) : std::nullopt;
    if (parsed.error && skip) {  // a command for a feature the file requires anyway
      result.status = TestStatus::Skip;
      result.message = *skip;
    } else if (parsed.error) {
      result.status = TestStatus::Error;
      result.message = parsed.error->format();
    } else if (std::optional<std::string> mismatch = countMismatches(*parsed.file, options, result)) {
      result.status = TestStatus::Error;
      result.message = ParseError{path, firstMismatchLine(*parsed.file), *mismatch}.format();
    } else {
      runParsed(*parsed.file, options, result);
    }
  } catch (const std::exception& e) {
    result.status = TestStatus::Error;
    result.message = std::string("internal error: ") + e.what();
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

TestResult runShaderTestFile(const std::string& path, const RunOptions& options) {
  std::error_code ec;
  const bool directory = std::filesystem::is_directory(path, ec);  // opens, and reads as empty
  std::ifstream in(path, std::ios::binary);
  if (!in || directory) {
    TestResult r;
    r.path = path;
    r.status = TestStatus::Error;
    r.message = path + (directory ? ": is a folder, not a .shader_test file" : ": cannot open the file");
    return r;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return runShaderTestText(path, buffer.str(), options);
}

}  // namespace pipette::shader_test
