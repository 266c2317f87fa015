// An edit of the text glslang reads: text inserted at a byte offset of the student's
// (normalized) source, in place of the `replaced` bytes there. The lowering's token rewrites are
// lists of these (never overlapping); textForGlslang applies them. Diagnostics keep pointing at
// the student's own text.
#pragma once
#include <cstddef>
#include <string>

namespace pipette::frontend {

struct SourceInsertion {
  size_t offset = 0;
  std::string text;
  size_t replaced = 0;
};

}  // namespace pipette::frontend
