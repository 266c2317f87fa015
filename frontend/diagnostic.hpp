// A message about the student's source with file, line and column, and its clang-style
// rendering: `file:line:col: error: message`, the offending line, and a caret under the column.
#pragma once
#include <string>
#include <vector>

namespace pipette::frontend {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;            // the student's path; empty for messages about no file
  int line = 0;                // 1-based; 0 when the message has no line
  int column = 0;              // 1-based byte column; 0 when unknown (no caret is drawn)
  std::string message;
  std::string sourceLineText;  // the text of `line` without its newline; empty = not shown
};

const char* severityName(Severity severity);  // "error", "warning", "note"

// `file:line:col: error: message` + "\n" + source line + "\n" + caret line + "\n".
// Parts that are unknown (line 0, column 0, no text) are left out.
std::string formatDiagnostic(const Diagnostic& diagnostic);
std::string formatDiagnostics(const std::vector<Diagnostic>& diagnostics);

bool hasErrors(const std::vector<Diagnostic>& diagnostics);

}  // namespace pipette::frontend
