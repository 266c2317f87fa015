// Checks of the three platforms' result files against the fields each one documents
// (../shared/reference.md "Grader output formats"): which keys may appear, which must, their
// types and allowed values. Returns the problems found, empty when the file conforms.
#pragma once
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pipette::grader::test {

using Problems = std::vector<std::string>;

inline void keysWithin(const nlohmann::json& j, const std::set<std::string>& allowed, const std::string& where, Problems& p) {
  if (!j.is_object()) return p.push_back(where + " is not an object");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!allowed.count(it.key())) p.push_back(where + ": undocumented key '" + it.key() + "'");
}

inline void require(const nlohmann::json& j, const std::string& key, nlohmann::json::value_t type, const std::string& where, Problems& p) {
  if (!j.contains(key)) return p.push_back(where + ": missing '" + key + "'");
  bool number = type == nlohmann::json::value_t::number_float;
  if (number ? !j[key].is_number() : j[key].type() != type) p.push_back(where + ": '" + key + "' has the wrong type");
}

inline void oneOf(const nlohmann::json& j, const std::string& key, const std::set<std::string>& values, const std::string& where, Problems& p) {
  if (j.contains(key) && (!j[key].is_string() || !values.count(j[key].get<std::string>())))
    p.push_back(where + ": '" + key + "' is not one of the documented values");
}

inline void dataUrlImages(const nlohmann::json& images, const std::string& where, Problems& p) {
  if (!images.is_array()) return p.push_back(where + ": images is not an array");
  for (const auto& i : images) {
    keysWithin(i, {"label", "url"}, where + " image", p);
    if (!i.contains("url") || !i["url"].is_string() || i["url"].get<std::string>().rfind("data:image/png;base64,", 0) != 0)
      p.push_back(where + ": an image url is not a PNG data URL");
  }
}

inline Problems checkGradescope(const nlohmann::json& j) {
  Problems p;
  using T = nlohmann::json::value_t;
  keysWithin(j, {"score", "execution_time", "output", "output_format", "test_output_format", "test_name_format", "visibility",
                 "stdout_visibility", "extra_data", "tests", "leaderboard"}, "results", p);
  const std::set<std::string> formats{"text", "html", "simple_format", "md", "ansi"};
  const std::set<std::string> visibilities{"hidden", "after_due_date", "after_published", "visible"};
  oneOf(j, "output_format", formats, "results", p);
  oneOf(j, "visibility", visibilities, "results", p);
  oneOf(j, "stdout_visibility", visibilities, "results", p);
  require(j, "tests", T::array, "results", p);
  for (const auto& t : j.value("tests", nlohmann::json::array())) {
    keysWithin(t, {"score", "max_score", "status", "name", "name_format", "number", "output", "output_format", "tags",
                   "visibility", "extra_data"}, "test", p);
    require(t, "name", T::string, "test", p);
    require(t, "score", T::number_float, "test", p);
    require(t, "max_score", T::number_float, "test", p);
    oneOf(t, "status", {"passed", "failed"}, "test", p);
    oneOf(t, "output_format", formats, "test", p);
    oneOf(t, "visibility", visibilities, "test", p);
    if (t.contains("number") && !t["number"].is_string()) p.push_back("test: 'number' is not a string");
  }
  return p;
}

inline Problems checkPrairieLearn(const nlohmann::json& j) {
  Problems p;
  using T = nlohmann::json::value_t;
  keysWithin(j, {"gradable", "score", "message", "output", "images", "tests", "format_errors", "feedback"}, "results", p);
  require(j, "gradable", T::boolean, "results", p);
  if (j.value("gradable", true)) {
    require(j, "score", T::number_float, "results", p);
    if (j.contains("score") && !(j["score"].get<double>() >= 0 && j["score"].get<double>() <= 1)) p.push_back("score outside [0, 1]");
  } else {
    require(j, "format_errors", T::array, "results", p);
  }
  if (j.contains("images")) dataUrlImages(j["images"], "results", p);
  for (const auto& t : j.value("tests", nlohmann::json::array())) {
    keysWithin(t, {"name", "description", "points", "max_points", "message", "output", "images"}, "test", p);
    require(t, "name", T::string, "test", p);
    require(t, "points", T::number_float, "test", p);
    require(t, "max_points", T::number_float, "test", p);
    if (t.contains("images")) dataUrlImages(t["images"], "test", p);
  }
  if (j.dump().size() > 1000 * 1000) p.push_back("larger than PrairieLearn's 1 MB");
  return p;
}

inline Problems checkClassroom(const nlohmann::json& j) {
  Problems p;
  using T = nlohmann::json::value_t;
  keysWithin(j, {"version", "status", "max_score", "tests"}, "result", p);
  if (j.value("version", 0) != 1) p.push_back("version is not 1");
  oneOf(j, "status", {"pass", "fail", "error"}, "result", p);
  require(j, "max_score", T::number_float, "result", p);
  require(j, "tests", T::array, "result", p);
  for (const auto& t : j.value("tests", nlohmann::json::array())) {
    keysWithin(t, {"name", "status", "score", "message", "test_code", "filename", "line_no", "duration"}, "test", p);
    require(t, "name", T::string, "test", p);
    require(t, "score", T::number_float, "test", p);
    oneOf(t, "status", {"pass", "fail", "error"}, "test", p);
  }
  return p;
}

}  // namespace pipette::grader::test
