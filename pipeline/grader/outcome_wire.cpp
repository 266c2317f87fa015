// The wire form mirrors the structs field by field; colours are [r, g, b, a] arrays and
// images {label, width, height, rgba8 bytes}. Images are 8-bit already when rendered, so
// nothing is lost on the way.
#include "pipeline/grader/outcome_wire.hpp"

#include <nlohmann/json.hpp>

namespace pipette::grader {
namespace {

using Json = nlohmann::json;

Json color(glm::vec4 c) { return Json::array({c.r, c.g, c.b, c.a}); }
glm::vec4 colorFrom(const Json& j) { return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>(), j[3].get<float>()}; }

Json sampleJson(const PixelSample& p) { return {{"x", p.x}, {"y", p.y}, {"e", color(p.expected)}, {"a", color(p.actual)}}; }
PixelSample sampleFrom(const Json& j) { return {j["x"].get<uint32_t>(), j["y"].get<uint32_t>(), colorFrom(j["e"]), colorFrom(j["a"])}; }

Json explanationJson(const Explanation& e) {
  Json j;
  if (e.region) j["region"] = {e.region->pixels, e.region->total, e.region->left, e.region->bottom, e.region->right, e.region->top};
  j["worst"] = Json::array();
  for (const PixelSample& p : e.worstPixels) j["worst"].push_back(sampleJson(p));
  if (e.tracedPixel) j["traced"] = sampleJson(*e.tracedPixel);
  j["trace"] = Json::array();
  for (const TraceStep& s : e.trace) j["trace"].push_back({s.file, s.line, s.variable, s.value, s.nan});
  j["nan"] = e.firstNan, j["diff"] = e.firstDifference, j["why"] = e.traceUnavailable, j["nonfinite"] = e.nonFinitePixels;
  return j;
}

Explanation explanationFrom(const Json& j) {
  Explanation e;
  if (j.contains("region")) {
    const Json& r = j["region"];
    e.region = MismatchRegion{r[0].get<uint64_t>(), r[1].get<uint64_t>(), r[2].get<uint32_t>(),
                              r[3].get<uint32_t>(), r[4].get<uint32_t>(), r[5].get<uint32_t>()};
  }
  for (const Json& p : j["worst"]) e.worstPixels.push_back(sampleFrom(p));
  if (j.contains("traced")) e.tracedPixel = sampleFrom(j["traced"]);
  for (const Json& s : j["trace"])
    e.trace.push_back({s[0].get<std::string>(), s[1].get<int>(), s[2].get<std::string>(), s[3].get<std::string>(), s[4].get<bool>()});
  e.firstNan = j["nan"].get<std::string>(), e.firstDifference = j["diff"].get<std::string>();
  e.traceUnavailable = j["why"].get<std::string>();
  e.nonFinitePixels = j["nonfinite"].get<uint64_t>();
  return e;
}

}  // namespace

std::string outcomeToWire(const TestOutcome& t) {
  Json images = Json::array();
  for (const LabeledImage& image : t.images)
    images.push_back({{"label", image.label}, {"w", image.image.width}, {"h", image.image.height},
                      {"px", Json::binary(image.image.toRgba8())}});
  Json j = {{"name", t.name}, {"score", t.score}, {"max", t.maxScore}, {"status", int(t.status)},
            {"vis", int(t.visibility)}, {"tags", t.tags}, {"summary", t.summary}, {"details", t.details},
            {"metric", t.metric}, {"format_errors", t.formatErrors}, {"images", images}, {"explanation", explanationJson(t.explanation)}};
  if (t.metricValue) j["value"] = *t.metricValue;
  std::vector<uint8_t> bytes = Json::to_cbor(j);
  return std::string(bytes.begin(), bytes.end());
}

TestOutcome outcomeFromWire(const std::string& bytes) {
  Json j = Json::from_cbor(bytes);
  TestOutcome t;
  t.name = j["name"].get<std::string>(), t.score = j["score"].get<double>(), t.maxScore = j["max"].get<double>();
  t.status = TestStatus(j["status"].get<int>()), t.visibility = Visibility(j["vis"].get<int>());
  t.tags = j["tags"].get<std::vector<std::string>>();
  t.summary = j["summary"].get<std::string>(), t.details = j["details"].get<std::string>();
  t.metric = j["metric"].get<std::string>();
  t.formatErrors = j["format_errors"].get<std::vector<std::string>>();
  if (j.contains("value")) t.metricValue = j["value"].get<double>();
  for (const Json& image : j["images"]) {
    Image img(image["w"].get<uint32_t>(), image["h"].get<uint32_t>());
    const auto& px = image["px"].get_binary();
    for (size_t i = 0; i < img.rgba.size() && i < px.size(); ++i) img.rgba[i] = float(px[i]) / 255.0f;
    t.images.push_back({image["label"].get<std::string>(), std::move(img)});
  }
  t.explanation = explanationFrom(j["explanation"]);
  return t;
}

}  // namespace pipette::grader
