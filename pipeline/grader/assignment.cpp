// Names of the assignment's enumerations, and its sums.
#include "pipeline/grader/assignment.hpp"

namespace pipette::grader {

const char* visibilityName(Visibility v) {
  switch (v) {
    case Visibility::Visible: return "visible";
    case Visibility::Hidden: return "hidden";
    case Visibility::AfterDueDate: return "after_due_date";
    case Visibility::AfterPublished: return "after_published";
  }
  return "visible";
}

const char* metricName(MetricKind m) {
  switch (m) {
    case MetricKind::Tolerance: return "tolerance";
    case MetricKind::Ssim: return "ssim";
    case MetricKind::Flip: return "flip";
    case MetricKind::Probes: return "probes";
    case MetricKind::Compile: return "compile";
    case MetricKind::ShaderTest: return "shader_test";
  }
  return "tolerance";
}

double Assignment::maxScore() const {
  double sum = 0;
  for (const TestSpec& t : tests) sum += t.points;
  return sum;
}

const TestSpec* Assignment::find(const std::string& name) const {
  for (const TestSpec& t : tests)
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace pipette::grader
