// What the formats share: choosing one, hiding what a student may not see yet, and the
// feedback text every format prints for a test.
#include "pipeline/grader/output_formats.hpp"

namespace pipette::grader {

bool parseOutputFormat(const std::string& name, OutputFormat& out) {
  static const std::pair<const char*, OutputFormat> kNames[] = {{"text", OutputFormat::Text},
                                                                {"json", OutputFormat::Json},
                                                                {"gradescope", OutputFormat::Gradescope},
                                                                {"prairielearn", OutputFormat::PrairieLearn},
                                                                {"classroom", OutputFormat::Classroom}};
  for (const auto& [n, f] : kNames)
    if (name == n) return out = f, true;
  return false;
}

TestOutcome visibleOutcome(const TestOutcome& t, const OutputOptions& o) {
  if (!o.student || t.visibility == Visibility::Visible) return t;
  TestOutcome hidden;
  hidden.name = t.name, hidden.score = t.score, hidden.maxScore = t.maxScore, hidden.status = t.status;
  hidden.visibility = t.visibility, hidden.tags = t.tags;
  hidden.summary = std::string("details hidden (") + visibilityName(t.visibility) + ")";
  return hidden;
}

std::string feedbackText(const TestOutcome& t) {
  std::string out = t.summary;
  if (!t.details.empty()) out += (out.empty() ? "" : "\n") + t.details;
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

std::string formatResult(const SubmissionResult& r, OutputFormat f, const OutputOptions& o) {
  switch (f) {
    case OutputFormat::Text: return formatText(r, o);
    case OutputFormat::Json: return toJson(r).dump(2) + "\n";
    case OutputFormat::Gradescope: return toGradescope(r, o).dump(2) + "\n";
    case OutputFormat::PrairieLearn: return toPrairieLearn(r, o).dump(2) + "\n";
    case OutputFormat::Classroom: return toClassroom(r, o).dump(2) + "\n";
  }
  return "";
}

}  // namespace pipette::grader
