// Normalization of line endings and the BOM, and the line table used to quote source lines.
#include "frontend/source_text.hpp"

#include <algorithm>
#include <cctype>

namespace pipette::frontend {

SourceText::SourceText(std::string_view raw) {
  if (raw.size() >= 3 && static_cast<unsigned char>(raw[0]) == 0xEF &&
      static_cast<unsigned char>(raw[1]) == 0xBB && static_cast<unsigned char>(raw[2]) == 0xBF) {
    raw.remove_prefix(3);
    hadBom_ = true;
  }
  text_.reserve(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) {
    char c = raw[i];
    if (c == '\r') {
      if (i + 1 < raw.size() && raw[i + 1] == '\n') ++i;  // CRLF -> LF
      c = '\n';                                          // bare CR -> LF
    }
    text_ += c;
  }
  lineStarts_.push_back(0);
  for (size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n' && i + 1 < text_.size()) lineStarts_.push_back(i + 1);
    if (text_[i] == '\0' && !firstNul_) firstNul_ = positionOf(i);
  }
}

std::string_view SourceText::line(int oneBasedLine) const {
  if (oneBasedLine < 1 || oneBasedLine > lineCount()) return {};
  size_t start = lineStarts_[oneBasedLine - 1];
  size_t end = text_.find('\n', start);
  if (end == std::string::npos) end = text_.size();
  return std::string_view(text_).substr(start, end - start);
}

SourcePosition SourceText::positionOf(size_t offset) const {
  auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
  int line = static_cast<int>(it - lineStarts_.begin());
  return {line, static_cast<int>(offset - lineStarts_[line - 1]) + 1};
}

namespace {
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
}  // namespace

int findWordColumn(std::string_view lineText, std::string_view word) {
  if (word.empty()) return 0;
  bool identLike = isIdentChar(word.front()) && isIdentChar(word.back());
  for (size_t pos = lineText.find(word); pos != std::string_view::npos;
       pos = lineText.find(word, pos + 1)) {
    if (!identLike) return static_cast<int>(pos) + 1;
    bool startOk = pos == 0 || !isIdentChar(lineText[pos - 1]);
    size_t end = pos + word.size();
    bool endOk = end >= lineText.size() || !isIdentChar(lineText[end]);
    if (startOk && endOk) return static_cast<int>(pos) + 1;
  }
  return 0;
}

int firstTextColumn(std::string_view lineText) {
  size_t pos = lineText.find_first_not_of(" \t");
  return pos == std::string_view::npos ? 1 : static_cast<int>(pos) + 1;
}

}  // namespace pipette::frontend
