// The student's source as the frontend hands it to glslang: UTF-8 BOM stripped, CRLF and bare
// CR line endings turned into LF (so glslang counts lines right), with a table of line starts.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pipette::frontend {

struct SourcePosition {
  int line = 0;    // 1-based
  int column = 0;  // 1-based byte column
};

class SourceText {
 public:
  SourceText() = default;
  explicit SourceText(std::string_view raw);

  const std::string& text() const { return text_; }
  int lineCount() const { return static_cast<int>(lineStarts_.size()); }
  // Text of a 1-based line without its newline; empty when out of range.
  std::string_view line(int oneBasedLine) const;
  SourcePosition positionOf(size_t offset) const;
  bool hadByteOrderMark() const { return hadBom_; }
  // Where the first NUL byte is (glslang silently stops reading there).
  std::optional<SourcePosition> firstNul() const { return firstNul_; }

 private:
  std::string text_;
  std::vector<size_t> lineStarts_;
  bool hadBom_ = false;
  std::optional<SourcePosition> firstNul_;
};

// Whole-word search for `word` on a line (identifier boundaries); 1-based column or 0.
int findWordColumn(std::string_view lineText, std::string_view word);
// First non-blank column of a line (1 when the line is blank).
int firstTextColumn(std::string_view lineText);

}  // namespace pipette::frontend
