// Clang-style rendering of diagnostics. The caret line copies tabs from the source line so
// the caret lands under the right character whatever the terminal's tab width.
#include "frontend/diagnostic.hpp"

#include <algorithm>

namespace pipette::frontend {

const char* severityName(Severity severity) {
  switch (severity) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

namespace {

std::string caretLine(const std::string& sourceLine, int column) {
  std::string caret;
  for (int i = 0; i + 1 < column; ++i) {
    bool tab = i < static_cast<int>(sourceLine.size()) && sourceLine[i] == '\t';
    caret += tab ? '\t' : ' ';
  }
  return caret + '^';
}

// Very long lines (generated or minified code) are shown as a window around the column.
constexpr int kMaxShownLine = 160;

void appendSourceLine(std::string& out, const std::string& line, int column) {
  if (static_cast<int>(line.size()) <= kMaxShownLine) {
    out += line + "\n";
    if (column > 0) out += caretLine(line, column) + "\n";
    return;
  }
  int start = std::max(0, (column > 0 ? column - 1 : 0) - kMaxShownLine / 2);
  std::string window = line.substr(start, kMaxShownLine);
  std::string prefix = start > 0 ? "..." : "";
  out += prefix + window + (start + kMaxShownLine < static_cast<int>(line.size()) ? "..." : "") + "\n";
  if (column > 0) out += std::string(prefix.size(), ' ') + caretLine(window, column - start) + "\n";
}

}  // namespace

std::string formatDiagnostic(const Diagnostic& d) {
  std::string out;
  if (!d.file.empty()) out += d.file + ":";
  if (d.line > 0) {
    out += std::to_string(d.line) + ":";
    if (d.column > 0) out += std::to_string(d.column) + ":";
  }
  if (!out.empty()) out += " ";
  out += severityName(d.severity);
  out += ": " + d.message + "\n";
  if (d.line > 0 && !d.sourceLineText.empty()) appendSourceLine(out, d.sourceLineText, d.column);
  return out;
}

std::string formatDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += formatDiagnostic(d);
  return out;
}

bool hasErrors(const std::vector<Diagnostic>& diagnostics) {
  for (const Diagnostic& d : diagnostics)
    if (d.severity == Severity::Error) return true;
  return false;
}

}  // namespace pipette::frontend
