// Gradescope's results.json (the autograder specification): a total `score`, top-level
// `output` and `visibility`, and `tests[]` with name, score, max_score, status
// (passed|failed), number, output, output_format, tags and visibility. A failed test's output
// is HTML so that its expected/actual/difference images show inline as data URLs; the test's
// own visibility is passed through and Gradescope enforces it.
#include <cstdio>

#include "pipeline/grader/image_budget.hpp"
#include "pipeline/grader/output_formats.hpp"
#include "pipeline/grader/text_format.hpp"

namespace pipette::grader {
namespace {

using Json = nlohmann::ordered_json;

std::string testHtml(const TestOutcome& t, ImageBudget& budget) {
  std::string html = "<pre>" + escapeHtml(feedbackText(t)) + "</pre>";
  if (t.status == TestStatus::Passed) return html;
  for (const LabeledImage& image : t.images) {
    std::optional<std::string> url = budget.take(image);
    if (!url) continue;
    html += "<figure style=\"display:inline-block;margin:4px\"><img alt=\"" + escapeHtml(image.label) + "\" src=\"" + *url +
            "\"><figcaption>" + escapeHtml(image.label) + "</figcaption></figure>";
  }
  return html;
}

}  // namespace

nlohmann::ordered_json toGradescope(const SubmissionResult& r, const OutputOptions& o) {
  ImageBudget budget(o.imageBudget);
  Json tests = Json::array();
  for (size_t i = 0; i < r.tests.size(); ++i) {
    const TestOutcome& t = r.tests[i];
    tests.push_back({{"name", t.name},
                     {"score", t.score},
                     {"max_score", t.maxScore},
                     {"status", t.status == TestStatus::Passed ? "passed" : "failed"},
                     {"number", std::to_string(i + 1)},
                     {"output", testHtml(t, budget)},
                     {"output_format", "html"},
                     {"tags", t.tags},
                     {"visibility", visibilityName(t.visibility)}});
  }
  std::string output = r.assignment + ": " + r.submission;
  for (const std::string& e : r.formatErrors) output += "\n" + e;
  if (budget.leftOut()) output += "\n(" + std::to_string(budget.leftOut()) + " images left out to keep the results small)";
  return {{"score", r.score}, {"output", output}, {"output_format", "text"}, {"visibility", "visible"},
          {"stdout_visibility", "hidden"}, {"tests", tests}};
}

}  // namespace pipette::grader
