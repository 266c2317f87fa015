// Levenshtein distance (case differences cost half, so `uLightdir` finds `uLightDir`).
#include "frontend/closest_name.hpp"

#include <algorithm>
#include <cctype>

namespace pipette::frontend {

size_t editDistance(std::string_view a, std::string_view b) {
  // Costs are doubled so that a case-only difference can cost 1 (half a substitution).
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = 2 * j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = 2 * i;
    for (size_t j = 1; j <= b.size(); ++j) {
      char x = a[i - 1], y = b[j - 1];
      size_t sub = x == y ? 0 : std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y)) ? 1 : 2;
      cur[j] = std::min({prev[j] + 2, cur[j - 1] + 2, prev[j - 1] + sub});
    }
    std::swap(prev, cur);
  }
  return (prev[b.size()] + 1) / 2;
}

std::string closestName(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best;
  size_t bestDistance = std::max<size_t>(1, name.size() / 3) + 1;
  for (const std::string& c : candidates) {
    size_t d = editDistance(name, c);
    if (d < bestDistance) bestDistance = d, best = c;
  }
  return best;
}

}  // namespace pipette::frontend
