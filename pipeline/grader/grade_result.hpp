// What grading a submission produced, as plain data every output format reads: per test the
// points, status, feedback text, images and the explanation of a mismatch; per submission
// the total, whether it was gradable at all (PrairieLearn's notion: a missing file or a
// compile error costs no attempt) and the format errors that made it not.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "pipeline/grader/assignment.hpp"
#include "pipeline/grader/image.hpp"

namespace pipette::grader {

enum class TestStatus { Passed, Failed, Error, NotRun };
const char* testStatusName(TestStatus s);  // "passed", "failed", "error", "not_run"

struct LabeledImage {
  std::string label;  // "expected", "actual", "difference", "mismatch (4x)"
  Image image;
};

// A pixel in GL window coordinates (bottom-left origin, as gl_FragCoord.xy - 0.5 counts).
struct PixelSample {
  uint32_t x = 0, y = 0;
  glm::vec4 expected{0.0f}, actual{0.0f};
};

// Where the picture is wrong.
struct MismatchRegion {
  uint64_t pixels = 0;                 // pixels beyond the tolerance
  uint64_t total = 0;
  uint32_t left = 0, bottom = 0, right = 0, top = 0;  // inclusive, GL window coordinates
};

// The student's shader at one pixel, as the debugger records it: every line with the values
// it produced (trace_provider.hpp fills it when a trace is available).
struct TraceStep {
  std::string file;
  int line = 0;
  std::string variable;  // the GLSL name written, or empty for a line with no named result
  std::string value;     // GLSL-formatted: "vec3(0.38, 0.67, 0.64)"
  bool nan = false;
};

struct Explanation {
  std::optional<MismatchRegion> region;
  std::vector<PixelSample> worstPixels;  // two or three, worst first
  std::optional<PixelSample> tracedPixel;
  std::vector<TraceStep> trace;          // the student's shader at tracedPixel, when captured
  uint64_t nonFinitePixels = 0;          // output pixels the shaders made NaN or infinite
  std::string firstNan;                  // "phong.frag:23: `spec` became NaN"
  std::string firstDifference;           // "`halfway` differs at phong.frag:23: expected ..., got ..."
  std::string traceUnavailable;          // why there is no trace, when there is none
};

struct TestOutcome {
  std::string name;
  double score = 0, maxScore = 0;
  TestStatus status = TestStatus::NotRun;
  Visibility visibility = Visibility::Visible;
  std::vector<std::string> tags;
  std::string summary;   // one line: "94.1% of pixels match (needs 99.9%)"
  std::string details;   // the feedback text: errors with file:line and caret, the explanation
  std::optional<double> metricValue;
  std::string metric;    // "tolerance", "ssim", ...
  std::vector<LabeledImage> images;  // expected, actual, difference (scene tests)
  Explanation explanation;
  // Compile and link errors in the student's files (file:line:col, the line and a caret):
  // they make the whole submission not gradable as it is.
  std::vector<std::string> formatErrors;
};

struct SubmissionResult {
  std::string submission;  // its folder's name
  std::string assignment;  // the assignment's name
  double score = 0, maxScore = 0;
  bool gradable = true;
  std::vector<std::string> formatErrors;  // compile errors, missing or refused files
  std::vector<TestOutcome> tests;
  double fraction() const { return maxScore > 0 ? score / maxScore : 0.0; }
};

}  // namespace pipette::grader
