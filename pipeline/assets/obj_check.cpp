// OBJ numbers read strictly (obj_check.hpp): each mistake is one MeshError naming path:line.
#include "pipeline/assets/obj_check.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "pipeline/assets/mesh.hpp"

namespace pipette::pipeline {
namespace {

bool isFiniteNumber(const std::string& word, float& value) {
  const char* begin = word.data() + (word.starts_with('+') ? 1 : 0);  // from_chars takes no '+'
  auto [end, ec] = std::from_chars(begin, word.data() + word.size(), value);
  return ec == std::errc() && end == word.data() + word.size() && std::isfinite(value);
}

bool isIndex(const std::string& text) {
  int value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size() && value != 0;
}

// v, v/t, v//n, v/t/n: the vertex index always, the others when written.
bool isCorner(const std::string& word) {
  std::vector<std::string> parts(1);
  for (char c : word) {
    if (c == '/') parts.emplace_back();
    else parts.back().push_back(c);
  }
  if (parts.size() > 3 || !isIndex(parts[0])) return false;
  if (parts.size() >= 2 && !parts[1].empty() && !isIndex(parts[1])) return false;
  if (parts.size() == 3 && !isIndex(parts[2])) return false;
  return true;
}

// The message for one line, or "" when it is right. `words` follow the keyword.
std::string lineProblem(const std::string& keyword, const std::vector<std::string>& words) {
  if (keyword == "f") {
    if (words.size() < 3) return "a face needs at least 3 corners (got " + std::to_string(words.size()) + ")";
    for (const std::string& w : words)
      if (!isCorner(w)) return "face corner '" + w + "' is not v, v/t, v//n or v/t/n with non-zero whole numbers";
    return "";
  }
  // How many numbers each kind of line takes: v x y z [w] or x y z r g b; vn x y z; vt u [v [w]].
  const size_t fewest = keyword == "vt" ? 1 : 3, most = keyword == "v" ? 7 : 3;
  if (words.size() < fewest || words.size() > most)
    return "'" + keyword + "' takes " + (fewest == most ? std::to_string(fewest) : std::to_string(fewest) + " to " + std::to_string(most)) +
           " numbers (got " + std::to_string(words.size()) + ")";
  for (const std::string& w : words) {
    float value = 0;
    if (!isFiniteNumber(w, value)) return "'" + w + "' is not a finite number";
  }
  return "";
}

}  // namespace

void checkObjText(const std::string& path, const std::string& text) {
  std::istringstream in(text);
  std::string line;
  for (uint32_t number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword != "v" && keyword != "vt" && keyword != "vn" && keyword != "f") continue;
    std::vector<std::string> rest;
    for (std::string w; words >> w;) rest.push_back(w);
    std::string problem = lineProblem(keyword, rest);
    if (!problem.empty()) throw MeshError(path + ":" + std::to_string(number) + ": " + problem);
  }
}

}  // namespace pipette::pipeline
