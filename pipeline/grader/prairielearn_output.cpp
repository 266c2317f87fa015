// PrairieLearn's external-grader results.json: `gradable`, `score` in [0, 1], `message`,
// `output`, `images[{label, url}]` and `tests[{name, points, max_points, message, output,
// images}]`. A submission that does not compile (or lacks a file) is `gradable: false` with
// `format_errors`, so the student loses no attempt. Images are data URLs inside a budget that
// keeps the file under PrairieLearn's 1 MB.
#include "pipeline/grader/image_budget.hpp"
#include "pipeline/grader/output_formats.hpp"

namespace pipette::grader {
namespace {

using Json = nlohmann::ordered_json;

Json imagesOf(const TestOutcome& t, ImageBudget& budget) {
  Json images = Json::array();
  if (t.status == TestStatus::Passed) return images;
  for (const LabeledImage& image : t.images)
    if (std::optional<std::string> url = budget.take(image)) images.push_back({{"label", t.name + ": " + image.label}, {"url", *url}});
  return images;
}

}  // namespace

nlohmann::ordered_json toPrairieLearn(const SubmissionResult& r, const OutputOptions& o) {
  if (!r.gradable) {
    std::string message = "Your submission could not be graded; fix these and submit again (no attempt was used):";
    return {{"gradable", false}, {"score", 0.0}, {"message", message}, {"format_errors", r.formatErrors}};
  }
  ImageBudget budget(o.imageBudget);
  Json tests = Json::array();
  for (const TestOutcome& full : r.tests) {
    TestOutcome t = visibleOutcome(full, o);
    tests.push_back({{"name", t.name}, {"points", t.score}, {"max_points", t.maxScore}, {"message", t.summary},
                     {"output", t.details}, {"images", imagesOf(t, budget)}});
  }
  std::string message = r.assignment + ": " + std::to_string(int(r.fraction() * 100.0 + 0.5)) + "%";
  if (budget.leftOut()) message += " (" + std::to_string(budget.leftOut()) + " images left out to stay under 1 MB)";
  return {{"gradable", true}, {"score", r.fraction()}, {"message", message}, {"output", ""}, {"images", Json::array()},
          {"tests", tests}};
}

}  // namespace pipette::grader
