// Reading `uniform T name[] = T[](a, b, c);` (and `uniform T[] name = ...`) on tokens: the
// count is the constructor's explicit size, else its top-level argument count.
#include "frontend/unsized_array_initializers.hpp"

namespace pipette::frontend {

namespace {

using Tokens = std::span<const GlslToken>;
constexpr size_t kNone = size_t(-1);

bool opens(std::string_view t) { return t == "(" || t == "[" || t == "{"; }
bool closes(std::string_view t) { return t == ")" || t == "]" || t == "}"; }

// The index of the token that closes the bracket at `open`, or kNone.
size_t closingToken(Tokens t, size_t open) {
  int depth = 0;
  for (size_t i = open; i < t.size(); ++i) {
    if (opens(t[i].text)) ++depth;
    if (closes(t[i].text) && --depth == 0) return i;
  }
  return kNone;
}

// The element count of the array constructor `T [ N? ] ( args )` starting at `i`, or "".
std::string constructorCount(Tokens t, size_t i) {
  if (i + 3 >= t.size() || t[i].kind != GlslToken::Kind::Identifier || t[i + 1].text != "[") return {};
  size_t j = i + 2;
  std::string explicitSize;
  if (t[j].kind == GlslToken::Kind::Number && j + 1 < t.size() && t[j + 1].text == "]") explicitSize = t[j++].text;
  if (t[j].text != "]" || j + 1 >= t.size() || t[j + 1].text != "(") return {};
  size_t close = closingToken(t, j + 1);
  if (close == kNone || close == j + 2) return {};  // unclosed, or no elements: glslang's error
  if (!explicitSize.empty()) return explicitSize;
  int count = 1, depth = 0;
  for (size_t k = j + 1; k < close; ++k) {
    if (opens(t[k].text)) ++depth;
    if (closes(t[k].text)) --depth;
    if (depth == 1 && t[k].text == ",") ++count;
  }
  return std::to_string(count);
}

}  // namespace

std::vector<SourceInsertion> sizeUnsizedUniformArrays(Tokens t) {
  std::vector<SourceInsertion> out;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i].kind != GlslToken::Kind::Identifier || t[i].text != "uniform") continue;
    // The rest of the declaration: qualifiers, type and declarators up to ';' (a '{' is a block).
    for (size_t j = i + 1; j < t.size() && t[j].text != ";" && t[j].text != "{"; ++j) {
      if (t[j].text == "(") {  // layout(...) or a constructor's arguments
        j = closingToken(t, j);
        if (j == kNone) break;
        continue;
      }
      if (t[j].text != "[" || j + 1 >= t.size() || t[j + 1].text != "]") continue;
      size_t k = j + 2;
      if (k + 1 < t.size() && t[k].kind == GlslToken::Kind::Identifier && t[k + 1].text == "=") ++k;  // T[] name =
      if (k >= t.size() || t[k].text != "=") continue;
      std::string count = constructorCount(t, k + 1);
      if (!count.empty()) out.push_back({t[j + 1].offset, count});
    }
  }
  return out;
}

}  // namespace pipette::frontend
