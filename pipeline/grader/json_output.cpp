// Pipette's own result JSON: everything the grader found except the images (which the HTML
// report and the platform formats carry), in a fixed key order so that equal results are
// equal bytes. Batches write one per submission and --merge reads them back.
#include <nlohmann/json.hpp>

#include "pipeline/grader/output_formats.hpp"

namespace pipette::grader {
namespace {

using Json = nlohmann::ordered_json;

Json color(glm::vec4 c) { return Json::array({c.r, c.g, c.b, c.a}); }

Json explanationJson(const Explanation& e) {
  Json j = Json::object();
  if (e.region)
    j["region"] = {{"pixels", e.region->pixels}, {"total", e.region->total}, {"left", e.region->left},
                   {"bottom", e.region->bottom}, {"right", e.region->right}, {"top", e.region->top}};
  Json worst = Json::array();
  for (const PixelSample& p : e.worstPixels)
    worst.push_back({{"x", p.x}, {"y", p.y}, {"expected", color(p.expected)}, {"actual", color(p.actual)}});
  if (!worst.empty()) j["worst_pixels"] = worst;
  if (!e.trace.empty()) {
    Json steps = Json::array();
    for (const TraceStep& s : e.trace)
      steps.push_back({{"file", s.file}, {"line", s.line}, {"variable", s.variable}, {"value", s.value}, {"nan", s.nan}});
    j["trace"] = steps;
  }
  if (e.nonFinitePixels) j["nan_pixels"] = e.nonFinitePixels;
  if (!e.firstNan.empty()) j["first_nan"] = e.firstNan;
  if (!e.firstDifference.empty()) j["first_difference"] = e.firstDifference;
  if (!e.traceUnavailable.empty()) j["trace_unavailable"] = e.traceUnavailable;
  return j;
}

}  // namespace

nlohmann::ordered_json toJson(const SubmissionResult& r) {
  Json tests = Json::array();
  for (const TestOutcome& t : r.tests) {
    Json j = {{"name", t.name}, {"score", t.score}, {"max_score", t.maxScore}, {"status", testStatusName(t.status)},
              {"visibility", visibilityName(t.visibility)}, {"tags", t.tags}, {"summary", t.summary}, {"details", t.details}};
    if (!t.metric.empty()) j["metric"] = t.metric;
    if (t.metricValue) j["value"] = *t.metricValue;
    Json e = explanationJson(t.explanation);
    if (!e.empty()) j["explanation"] = e;
    tests.push_back(j);
  }
  return {{"assignment", r.assignment}, {"submission", r.submission}, {"score", r.score}, {"max_score", r.maxScore},
          {"gradable", r.gradable}, {"format_errors", r.formatErrors}, {"tests", tests}};
}

// Everything but the explanations and images, which the merge does not need.
SubmissionResult fromJson(const nlohmann::json& j) {
  SubmissionResult r;
  r.assignment = j.at("assignment").get<std::string>();
  r.submission = j.at("submission").get<std::string>();
  r.score = j.at("score").get<double>();
  r.maxScore = j.at("max_score").get<double>();
  r.gradable = j.at("gradable").get<bool>();
  r.formatErrors = j.at("format_errors").get<std::vector<std::string>>();
  for (const auto& t : j.at("tests")) {
    TestOutcome o;
    o.name = t.at("name").get<std::string>();
    o.score = t.at("score").get<double>();
    o.maxScore = t.at("max_score").get<double>();
    std::string status = t.at("status").get<std::string>();
    for (TestStatus s : {TestStatus::Passed, TestStatus::Failed, TestStatus::Error, TestStatus::NotRun})
      if (status == testStatusName(s)) o.status = s;
    std::string visibility = t.at("visibility").get<std::string>();
    for (Visibility v : {Visibility::Visible, Visibility::Hidden, Visibility::AfterDueDate, Visibility::AfterPublished})
      if (visibility == visibilityName(v)) o.visibility = v;
    o.tags = t.at("tags").get<std::vector<std::string>>();
    if (t.contains("metric")) o.metric = t["metric"].get<std::string>();
    if (t.contains("value")) o.metricValue = t["value"].get<double>();
    o.summary = t.at("summary").get<std::string>();
    o.details = t.at("details").get<std::string>();
    r.tests.push_back(std::move(o));
  }
  return r;
}

}  // namespace pipette::grader
