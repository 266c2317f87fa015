// A light GLSL tokenizer for the frontend's own checks (the #version line, which legacy names
// a shader uses, macro-expansion size). Comments are skipped; it is not a preprocessor.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace pipette::frontend {

struct GlslToken {
  enum class Kind { Identifier, Number, Punct };
  Kind kind = Kind::Punct;
  std::string_view text;
  size_t offset = 0;       // byte offset in the (normalized) source
  int line = 0;            // 1-based
  bool firstOnLine = false;
};

std::vector<GlslToken> tokenizeGlsl(std::string_view text);

}  // namespace pipette::frontend

namespace pipette::frontend {

// Byte offset of the first use of identifier `word` outside comments, or npos.
size_t findIdentifier(std::string_view text, std::string_view word);

// The names of the functions the tokens declare or define (`type name(` at file scope), up to
// line `lastLine` when it is given.
std::vector<std::string> declaredFunctionNames(const std::vector<GlslToken>& tokens, int lastLine = 0);

}  // namespace pipette::frontend
