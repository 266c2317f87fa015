// Capture's views of its recording (capture.hpp): the chosen lane's inputs, uniforms and
// outputs by role, and the student's file and line for a Module::lines index, through the
// shader's SourceMap.
#include "pipeline/debugger/capture.hpp"

#include <algorithm>

namespace pipette::debugger {

namespace {

using dbg::VariableRole;

// Every variable of `role` the student can name (not the compiler's temporaries), with its
// value at the start of the run (inputs, uniforms) or at its end (outputs).
std::vector<NamedValue> variablesOfRole(const Capture& c, VariableRole role, bool atEnd) {
  std::vector<NamedValue> out;
  const dbg::LaneRecording& r = c.lane();
  const dbg::DebugInfo& info = r.debugInfo();
  for (uint32_t i = 0; i < info.variables.size(); ++i) {
    const dbg::Variable& v = info.variables[i];
    if (v.role != role || v.temporary) continue;
    if (role == VariableRole::Uniform && v.type.kind == dbg::GlslType::Kind::Opaque) continue;
    NamedValue n;
    n.name = c.studentName(v.name);
    n.variable = i;
    if (atEnd) {
      n.value = r.finalValue(i);
    } else {
      std::optional<dbg::Value> start = r.valueAtTime(i, 0);
      n.value = start ? *start : r.finalValue(i);
    }
    out.push_back(std::move(n));
  }
  return out;
}

}  // namespace

std::vector<NamedValue> Capture::inputs() const { return variablesOfRole(*this, VariableRole::Input, false); }
std::vector<NamedValue> Capture::uniforms() const { return variablesOfRole(*this, VariableRole::Uniform, false); }
std::vector<NamedValue> Capture::outputs() const { return variablesOfRole(*this, VariableRole::Output, true); }

std::string Capture::studentName(const std::string& compiledName) const {
  if (!compiledName.starts_with("pipette_")) return compiledName;
  const std::string gl = "gl_" + compiledName.substr(8);
  return std::find(legacyNames.begin(), legacyNames.end(), gl) != legacyNames.end() ? gl : compiledName;
}

std::string Capture::fileOf(uint32_t line) const {
  const interp::Module& m = module();
  if (line == 0 || line >= m.lines.size()) return "";
  const uint32_t file = m.lines[line].fileIndex;
  return file < m.sourceFiles.size() ? m.sourceFiles[file] : "";
}

uint32_t Capture::lineNumberOf(uint32_t line) const {
  const interp::Module& m = module();
  if (line == 0 || line >= m.lines.size()) return 0;
  return sourceMap.toStudent(m.lines[line].line);
}

std::string Capture::sourceText(uint32_t file, uint32_t lineNumber) const {
  if (file >= sourceLines.size() || lineNumber == 0 || lineNumber > sourceLines[file].size()) return "";
  return sourceLines[file][lineNumber - 1];
}

}  // namespace pipette::debugger
