// Diagnoses in words.
#include "interpreter/debug/diagnoses.hpp"

#include <algorithm>
#include <spirv/unified1/spirv.hpp>

#include "interpreter/debug/glsl_builtins.hpp"

namespace pipette::interp::debug {

namespace {

std::string lanesList(const std::vector<uint32_t>& lanes) {
  std::string out = lanes.size() == 1 ? "lane " : "lanes ";
  for (size_t i = 0; i < lanes.size(); ++i) out += (i ? ", " : "") + std::to_string(lanes[i]);
  return out;
}

std::string prefixed(const Module& m, uint32_t line, const std::string& text) {
  std::string where = describeLine(m, line);
  return where.empty() ? text : where + ": " + text;
}

}  // namespace

std::string describeLine(const Module& m, uint32_t line) {
  if (line == 0 || line >= m.lines.size()) return "";
  const SourceLine& l = m.lines[line];
  std::string file = l.fileIndex < m.sourceFiles.size() ? m.sourceFiles[l.fileIndex] : "";
  return (file.empty() ? "<shader>" : file) + ":" + std::to_string(l.line);
}

std::string describe(const LaneRecording& r, const NanOrigin& origin) {
  const Module& m = r.module();
  const std::string result = formatValue(origin.result);
  if (origin.instruction == ~0u) {
    const Variable& v = r.debugInfo().variables[origin.variable];
    return "the " + origin.operation + " " + v.name + " holds " + result + " from the start";
  }
  std::vector<std::string> shown;
  std::string from;
  for (const NanOrigin::Operand& o : origin.operands) {
    shown.push_back(o.label.empty() ? formatValue(o.value) : o.label);
    if (!o.label.empty()) from += (from.empty() ? " from " : ", ") + o.label + " = " + formatValue(o.value);
  }
  std::string expression;
  if (origin.infix && shown.size() == 2) expression = shown[0] + " " + origin.operation + " " + shown[1];
  else if (origin.infix && shown.size() == 1) expression = origin.operation + shown[0];
  else {
    expression = origin.operation + "(";
    for (size_t i = 0; i < shown.size(); ++i) expression += (i ? ", " : "") + shown[i];
    expression += ")";
  }
  const uint32_t line = m.instructions[origin.instruction].sourceLine;
  return prefixed(m, line, expression + " made " + result + from);
}

std::string describe(const LaneRecording& r, const UnsetRead& read) {
  const Module& m = r.module();
  const Variable& v = r.debugInfo().variables[read.variable];
  std::string what = v.name + read.path;
  if (v.role == VariableRole::Parameter) what = "the parameter " + what;
  return prefixed(m, m.instructions[read.instruction].sourceLine,
                  what + " is read before anything was written to it (its value is undefined)");
}

std::string describe(const Recording& r, const DivergenceNote& note) {
  const Module& m = *r.module;
  const Instruction& branch = m.instructions[note.instruction];
  // Group the lanes by where they went; name the way by the condition or the case.
  std::vector<std::pair<int32_t, std::vector<uint32_t>>> ways;
  std::vector<int32_t> values;
  for (uint32_t i = 0; i < note.targets.size(); ++i) {
    if (note.targets[i] < 0) continue;
    auto it = std::find_if(ways.begin(), ways.end(), [&](const auto& w) { return w.first == note.targets[i]; });
    if (it == ways.end()) {
      ways.push_back({note.targets[i], {}});
      values.push_back(note.values[i]);
      it = ways.end() - 1;
    }
    it->second.push_back(i);
  }
  std::string text = "the quad's lanes went different ways at this ";
  text += branch.opcode == spv::OpSwitch ? "switch: " : "condition: ";
  for (size_t w = 0; w < ways.size(); ++w) {
    text += (w ? "; " : "") + lanesList(ways[w].second) + " ";
    if (branch.opcode == spv::OpSwitch) text += "on " + std::to_string(values[w]);
    else text += values[w] ? "true" : "false";
  }
  return prefixed(m, branch.sourceLine, text + " (derivatives and texture level of detail across "
                                               "the quad are undefined where they differ)");
}

std::string describe(const LaneRecording& r, const DerivativeNote& note) {
  const Module& m = r.module();
  const Instruction& in = m.instructions[note.instruction];
  bool infix = false;
  std::vector<uint32_t> missing;
  for (uint32_t i = 0; i < 4; ++i)
    if ((note.missingLanes >> i) & 1u) missing.push_back(i);
  return prefixed(m, in.sourceLine,
                  operationName(in.opcode, 0, &infix) + " ran while " + lanesList(missing) +
                      " of the quad did not (discarded or in another branch): the difference uses "
                      "values they computed earlier, and is undefined in GLSL");
}

}  // namespace pipette::interp::debug
