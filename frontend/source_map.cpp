// SourceMap look-ups (source_map.hpp): a handful of segments, searched in order.
#include "frontend/source_map.hpp"

namespace pipette::frontend {

uint32_t SourceMap::toStudent(uint32_t compiledLine) const {
  if (segments_.empty()) return compiledLine;
  for (const Segment& s : segments_)
    if (compiledLine >= s.compiledFirst && compiledLine < s.compiledFirst + s.count)
      return s.studentFirst + (compiledLine - s.compiledFirst);
  return 0;
}

uint32_t SourceMap::toCompiled(uint32_t studentLine) const {
  if (segments_.empty()) return studentLine;
  for (const Segment& s : segments_)
    if (studentLine >= s.studentFirst && studentLine < s.studentFirst + s.count)
      return s.compiledFirst + (studentLine - s.studentFirst);
  return 0;
}

}  // namespace pipette::frontend
