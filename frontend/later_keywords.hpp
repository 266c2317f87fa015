// Words that are keywords only from some GLSL version on and plain identifiers before
// (`float mat4x2;` is legal GLSL 1.10): the lowering renames them when it parses at a later
// version, and messages say which version made a word a keyword.
#pragma once
#include <span>
#include <string_view>

namespace pipette::frontend {

struct LaterKeyword {
  int desktopSince;  // the first desktop GLSL version where the word is a keyword
  bool esToo;        // a keyword in GLSL ES 3.x but an identifier in GLSL ES 1.00
  std::string_view word;
};

std::span<const LaterKeyword> laterKeywords();
const LaterKeyword* findLaterKeyword(std::string_view word);  // nullptr for other words

}  // namespace pipette::frontend
