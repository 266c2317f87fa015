// A float's exact value as a decimal: 17 significant digits always bring a double back
// exactly (and every float is a double), with ".0" added when the digits alone would read as
// an integer literal.
#include "frontend/float_literals.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace pipette::frontend {

namespace {

bool onDirectiveOtherThanDefine(std::span<const GlslToken> tokens, size_t i) {
  size_t first = i;
  while (first > 0 && !tokens[first].firstOnLine) --first;
  if (tokens[first].text != "#") return false;
  return !(first + 1 < tokens.size() && tokens[first + 1].text == "define" && tokens[first + 1].line == tokens[first].line);
}

// The digits of a decimal float literal without its suffix, or empty when it is not one.
std::string_view floatDigits(std::string_view t) {
  if (t.starts_with("0x") || t.starts_with("0X")) return {};
  if (t.ends_with("lf") || t.ends_with("LF")) return {};
  std::string_view digits = t.ends_with("f") || t.ends_with("F") ? t.substr(0, t.size() - 1) : t;
  if (digits.find_first_of(".eE") == std::string_view::npos) return {};
  if (digits.find_first_not_of("0123456789.eE+-") != std::string_view::npos) return {};
  return digits;
}

}  // namespace

std::vector<SourceInsertion> roundFloatLiterals(std::span<const GlslToken> tokens) {
  std::vector<SourceInsertion> out;
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i].kind != GlslToken::Kind::Number) continue;
    std::string_view digits = floatDigits(tokens[i].text);
    if (digits.empty() || onDirectiveOtherThanDefine(tokens, i)) continue;
    std::string text(digits);
    char* end = nullptr;
    float f = std::strtof(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(f)) continue;
    if (double(f) == std::strtod(text.c_str(), nullptr)) continue;  // already exact
    char exact[40];
    std::snprintf(exact, sizeof exact, "%.17g", double(f));
    std::string replacement(exact);
    if (replacement.find_first_of(".e") == std::string::npos) replacement += ".0";
    out.push_back({tokens[i].offset, replacement, digits.size()});
  }
  return out;
}

}  // namespace pipette::frontend
