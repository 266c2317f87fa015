// Small text helpers the output formats share: a number as people write it (3, 5.697, 0.25)
// and text made safe inside HTML.
#pragma once
#include <string>

namespace pipette::grader {

std::string formatNumber(double value);  // printf's %g
std::string escapeHtml(const std::string& text);

}  // namespace pipette::grader
