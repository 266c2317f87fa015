// An assignment as plain data: the files a submission must contain, the instructor's
// reference solution, default limits, and the tests — each with its points, what it runs (a
// compile check, a scene, a .shader_test), what the output is compared against and how,
// partial credit, visibility, dependencies and limits. assignment_file.cpp reads it from TOML
// (docs/autograding.md).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

namespace pipette::grader {

// Gradescope's four (PrairieLearn and GitHub Classroom show every test).
enum class Visibility { Visible, Hidden, AfterDueDate, AfterPublished };
const char* visibilityName(Visibility v);  // "visible", "hidden", "after_due_date", "after_published"

struct Limits {
  uint64_t instructions = 1'000'000;  // per shader invocation (a vertex or a fragment)
  double seconds = 10.0;              // wall time of the test
  uint64_t memoryMb = 1024;           // address space the test may add
};

// The hard ceilings an assignment file may not go past (so a typo cannot disarm them).
inline constexpr uint64_t kMaxInstructions = 1'000'000'000;
inline constexpr double kMaxSeconds = 600.0;
inline constexpr uint64_t kMaxMemoryMb = 16384;

enum class MetricKind { Tolerance, Ssim, Flip, Probes, Compile, ShaderTest };
const char* metricName(MetricKind m);

// How an image is compared and credited. The metric's value is:
//   tolerance  the fraction of pixels with a channel off by more than `tolerance` (lower is better)
//   ssim       the mean SSIM (higher is better)
//   flip       the mean FLIP error (lower is better)
//   probes     the fraction of probes that fail (lower is better)
// Full credit at `fullCredit` or better, none at `noCredit` or worse, linear in between.
struct Comparison {
  MetricKind metric = MetricKind::Tolerance;
  float tolerance = 2.0f / 255.0f;
  bool compareAlpha = false;
  float pixelsPerDegree = 0.0f;  // flip; 0 = the paper's 67
  double fullCredit = 0.0, noCredit = 0.0;
  bool higherIsBetter() const { return metric == MetricKind::Ssim; }
};

// A piglit-style probe: the pixel at (x, y), GL's window coordinates (bottom-left origin).
struct Probe {
  uint32_t x = 0, y = 0;
  glm::vec4 color{0.0f};
  bool rgba = false;  // compare alpha too
  float tolerance = 0.01f;
  int line = 0;
};

struct TestSpec {
  std::string name;
  double points = 0;
  int line = 0;  // of its [[tests]] header, for messages
  // What runs: a scene's shaders compiled and linked only (Compile), a scene rendered
  // (Tolerance/Ssim/Flip/Probes), or a .shader_test file (ShaderTest).
  std::string scene;       // resolved path
  std::string shaderTest;  // resolved path
  std::string expectedImage;  // a reference PNG (resolved); empty: the reference solution's render
  Comparison compare;
  std::vector<Probe> probes;
  std::vector<std::string> dependsOn;
  Visibility visibility = Visibility::Visible;
  std::vector<std::string> tags;
  Limits limits;
  bool rendersImage() const { return !scene.empty() && compare.metric != MetricKind::Compile; }
  bool comparesWithReference() const { return rendersImage() && probes.empty() && expectedImage.empty(); }
};

struct Assignment {
  std::string path;  // the assignment file
  std::string dir;   // its folder; relative paths are resolved against it
  std::string name;
  std::vector<std::string> files;  // what a submission must contain (plain names, no folders)
  std::string referenceDir;        // the instructor's solution (the same names); empty: none
  uint64_t maxFileBytes = 256 * 1024;  // a submitted file larger than this is refused
  Limits limits;
  std::vector<TestSpec> tests;
  double maxScore() const;
  const TestSpec* find(const std::string& name) const;
};

}  // namespace pipette::grader
