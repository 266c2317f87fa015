// How the lines of the text glslang compiled map back to the student's file. Pipette wraps
// some shaders before compiling them (a Shadertoy shader gets a prelude and a main()), which
// shifts the student's lines; errors and the debugger both map through this table, so both
// show the student's own numbering. An empty map is the identity.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace pipette::frontend {

class SourceMap {
 public:
  // Compiled lines [compiledFirst, compiledFirst + count) are the student's lines
  // studentFirst, studentFirst + 1, ... (all 1-based).
  struct Segment { uint32_t compiledFirst, count, studentFirst; };

  void addSegment(uint32_t compiledFirst, uint32_t count, uint32_t studentFirst) {
    segments_.push_back({compiledFirst, count, studentFirst});
  }
  bool identity() const { return segments_.empty(); }
  // The student's line for a compiled line; 0 for a line Pipette added (a prelude).
  uint32_t toStudent(uint32_t compiledLine) const;
  // The compiled line holding a student's line; 0 if none does.
  uint32_t toCompiled(uint32_t studentLine) const;
  const std::vector<Segment>& segments() const { return segments_; }

 private:
  std::vector<Segment> segments_;  // empty: identity
};

}  // namespace pipette::frontend
