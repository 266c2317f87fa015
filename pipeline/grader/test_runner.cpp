// Running and judging one test.
#include "pipeline/grader/test_runner.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "pipeline/grader/image_compare.hpp"
#include "pipeline/grader/pixel_tracer.hpp"
#include "pipeline/grader/scene_case.hpp"
#include "pipeline/grader/scoring.hpp"
#include "pipeline/grader/trace_analysis.hpp"
#include "pipeline/shader_test/shader_test_runner.hpp"

namespace pipette::grader {
namespace {

TestOutcome startOutcome(const TestSpec& t) {
  TestOutcome o;
  o.name = t.name, o.maxScore = t.points, o.visibility = t.visibility, o.tags = t.tags;
  o.metric = metricName(t.compare.metric);
  return o;
}

// Compile errors are the student's: the test is an error, and the submission not gradable.
bool reportCompileErrors(const SceneRun& run, TestOutcome& o) {
  if (run.compiled) return false;
  o.status = TestStatus::Error;
  o.summary = "the shaders do not compile";
  for (const std::string& e : run.compileErrors) o.details += e;
  o.formatErrors = run.compileErrors;
  return true;
}

// The trace at the worst pixel, and the comparison with the reference's trace there.
void explainWithTrace(const pipeline::Scene& student, const TestSpec& t, const ReferenceImages& refs, Explanation& e) {
  if (e.worstPixels.empty()) return;
  const PixelSample& at = e.worstPixels.front();
  e.tracedPixel = at;
  std::unique_ptr<PixelTracer> tracer = makePixelTracer();
  std::optional<std::vector<TraceStep>> trace = tracer->traceFragment(student, at.x, at.y, e.traceUnavailable);
  if (!trace) return;
  e.trace = *trace;
  e.firstNan = describeFirstNan(e.trace);
  if (refs.referenceFiles().empty()) return;
  std::string why;
  if (auto ref = tracer->traceFragment(sceneWithFiles(t.scene, refs.referenceFiles()), at.x, at.y, why))
    e.firstDifference = describeFirstDifference(e.trace, *ref);
}

std::string explanationText(const Explanation& e) {
  std::string out;
  if (!e.trace.empty()) out += "Your shader at pixel (" + std::to_string(e.tracedPixel->x) + ", " + std::to_string(e.tracedPixel->y) + "):\n" + formatTrace(e.trace);
  if (!e.firstNan.empty()) out += e.firstNan + "\n";
  if (!e.firstDifference.empty()) out += e.firstDifference + "\n";
  return out;
}

// The picture-only guess about black pixels gives way to the count of NaN pixels, when there
// are any: the same place, now known for certain.
void replaceBlackPixelHint(std::string& details, const std::string& nanSentence) {
  size_t at = details.find(" pixels are black in yours but not in the expected picture");
  if (at == std::string::npos) return (void)(details += nanSentence + "\n");
  size_t start = details.rfind('\n', at), end = details.find('\n', at);
  start = start == std::string::npos ? 0 : start + 1;
  details.replace(start, end == std::string::npos ? std::string::npos : end - start, nanSentence);
}

void runSceneTest(const TestSpec& t, const SubmissionFiles& files, const ReferenceImages& refs, TestOutcome& o) {
  pipeline::Scene scene = sceneWithFiles(t.scene, files.contents);
  SceneRun run = runScene(scene, t.limits.instructions, t.compare.metric != MetricKind::Compile);
  if (reportCompileErrors(run, o)) return;
  if (t.compare.metric == MetricKind::Compile) {
    applyCredit(o, 1.0);
    o.summary = "the shaders compile and link";
    o.details = run.warnings;
    return;
  }
  if (!run.rendered) {
    o.status = TestStatus::Failed;
    o.summary = "the shader did not finish";
    o.details = run.runtimeError + "\n";
    return;
  }
  const Image* expected = refs.find(t.name);
  ImageVerdict v = t.probes.empty() ? judgeImage(t.compare, *expected, run.image) : judgeProbes(t.compare, t.probes, run.image);
  applyCredit(o, v.credit);
  o.metricValue = v.value, o.summary = v.summary, o.details = v.details, o.images = std::move(v.images);
  o.explanation = std::move(v.explanation);
  if (o.status == TestStatus::Passed) return;
  if (NonFinitePixels n = findNonFinitePixels(scene, t.limits.instructions); n.count > 0) {
    o.explanation.nonFinitePixels = n.count;
    replaceBlackPixelHint(o.details, std::to_string(n.count) + " pixels of your output are NaN or infinite (the first at (" +
                                         std::to_string(n.firstX) + ", " + std::to_string(n.firstY) +
                                         "); an 8-bit image stores them as black): sqrt, pow, normalize or a division "
                                         "of a value that can be negative or zero?");
  }
  explainWithTrace(scene, t, refs, o.explanation);
  o.details += explanationText(o.explanation);
}

// "line 30: probe ..." with the line number of the instructor's file.
std::string withOriginalLine(const std::string& message, const std::vector<int>& originalLine) {
  int line = 0, consumed = 0;
  if (std::sscanf(message.c_str(), "line %d:%n", &line, &consumed) != 1 || consumed == 0) return message;
  if (line < 1 || size_t(line) > originalLine.size() || originalLine[size_t(line - 1)] == 0) return message;
  return "line " + std::to_string(originalLine[size_t(line - 1)]) + ":" + message.substr(size_t(consumed));
}

void runShaderTestTest(const TestSpec& t, const SubmissionFiles& files, TestOutcome& o) {
  std::ifstream in(t.shaderTest, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  shader_test::RunOptions options;
  options.instructionBudget = t.limits.instructions;
  SubstitutedShaderTest substituted = substituteShaderFiles(text.str(), files.contents);
  shader_test::TestResult r = shader_test::runShaderTestText(t.shaderTest, substituted.text, options);
  applyCredit(o, r.status == shader_test::TestStatus::Pass ? 1.0 : 0.0);
  o.summary = std::string("piglit result: ") + shader_test::statusName(r.status);
  for (const std::string& f : r.failures) o.details += withOriginalLine(f, substituted.originalLine) + "\n";
  if (r.failures.empty() && !r.message.empty() && r.status != shader_test::TestStatus::Pass) o.details += r.message + "\n";
  if (r.status == shader_test::TestStatus::Error) o.status = TestStatus::Error, o.details += r.diagnostics;
}

}  // namespace

SubstitutedShaderTest substituteShaderFiles(const std::string& text, const std::map<std::string, std::string>& files) {
  SubstitutedShaderTest out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  auto emit = [&](const std::string& l, int original) { out.text += l + "\n", out.originalLine.push_back(original); };
  while (std::getline(in, line)) {
    ++number;
    std::string stage = line == "[vertex shader file]" ? "vertex" : line == "[fragment shader file]" ? "fragment" : "";
    std::string name;
    if (stage.empty() || !std::getline(in, name)) {
      emit(line, number);
      continue;
    }
    ++number;
    while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
    auto it = files.find(name);
    if (it == files.end()) {
      emit(line, number - 1), emit(name, number);
      continue;
    }
    emit("[" + stage + " shader]", number - 1);
    std::istringstream source(it->second);
    for (std::string s; std::getline(source, s);) emit(s, 0);
  }
  return out;
}

TestOutcome runTest(const TestSpec& t, const SubmissionFiles& files, const ReferenceImages& refs) {
  TestOutcome o = startOutcome(t);
  if (!t.shaderTest.empty()) runShaderTestTest(t, files, o);
  else runSceneTest(t, files, refs, o);
  return o;
}

}  // namespace pipette::grader
