// The debug side table's look-ups: the variable at a register address, scopes, source files,
// breakpoint binding.
#include "interpreter/debug/debug_info.hpp"

#include <algorithm>

namespace pipette::interp::debug {

const Variable* DebugInfo::variableAt(uint32_t address, uint32_t* word) const {
  auto it = std::upper_bound(ranges.begin(), ranges.end(), address,
                             [](uint32_t a, const Range& r) { return a < r.begin; });
  if (it == ranges.begin()) return nullptr;
  --it;
  if (address >= it->end) return nullptr;
  if (word) *word = (address - it->begin) / uint32_t(kLanes);
  return &variables[it->variable];
}

bool DebugInfo::inScope(const Variable& v, uint32_t function, uint32_t block) const {
  if (v.function < 0) return true;
  return uint32_t(v.function) == function && block >= v.scopeBegin && block < v.scopeEnd;
}

int32_t DebugInfo::findFile(const Module& m, std::string_view path) const {
  for (size_t i = 0; i < m.sourceFiles.size(); ++i)
    if (m.sourceFiles[i] == path) return int32_t(i);
  auto baseName = [](std::string_view p) {
    size_t slash = p.find_last_of("/\\");
    return slash == std::string_view::npos ? p : p.substr(slash + 1);
  };
  for (size_t i = 0; i < m.sourceFiles.size(); ++i)
    if (baseName(m.sourceFiles[i]) == baseName(path)) return int32_t(i);
  return -1;
}

BreakpointBinding DebugInfo::bindBreakpoint(uint32_t file, uint32_t line) const {
  BreakpointBinding b;
  auto it = std::lower_bound(lineTable.begin(), lineTable.end(), std::make_pair(file, line),
                             [](const LineEntry& e, const std::pair<uint32_t, uint32_t>& key) {
                               return std::make_pair(e.file, e.line) < key;
                             });
  if (it == lineTable.end() || it->file != file) return b;
  b.bound = true;
  b.file = file;
  b.line = it->line;
  for (; it != lineTable.end() && it->file == file && it->line == b.line; ++it) b.instructions.push_back(it->instruction);
  return b;
}

std::vector<uint32_t> DebugInfo::linesWithCode(uint32_t file) const {
  std::vector<uint32_t> lines;
  for (const LineEntry& e : lineTable)
    if (e.file == file && (lines.empty() || lines.back() != e.line)) lines.push_back(e.line);
  return lines;
}

}  // namespace pipette::interp::debug
