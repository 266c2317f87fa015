// "Did you mean ...?": the candidate closest to a misspelt name by edit distance.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace pipette::frontend {

size_t editDistance(std::string_view a, std::string_view b);

// The closest candidate within a distance that still looks like a typo (about a third of the
// name), else empty.
std::string closestName(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace pipette::frontend
