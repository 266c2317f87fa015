// An edit of the text glslang reads: text inserted at a byte offset of the student's
// (normalized) source. The lowering's token rewrites are lists of these; textForGlslang applies
// them. Diagnostics keep pointing at the student's own text.
#pragma once
#include <cstddef>
#include <string>

namespace pipette::frontend {

struct SourceInsertion {
  size_t offset = 0;
  std::string text;
};

}  // namespace pipette::frontend
