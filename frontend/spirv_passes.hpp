// Optional spirv-opt "performance" optimization for render mode. Debug line info (OpLine) is
// kept where spirv-opt keeps it; the result is validated again. Shaders whose code would blow up
// when every call is inlined (piglit's *-inline-explosion) are left unoptimized, with a note.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "frontend/diagnostic.hpp"

namespace pipette::frontend {

// Instructions after inlining every call, estimated from the call graph (saturating).
uint64_t estimateInlinedSize(const std::vector<uint32_t>& words);
inline constexpr uint64_t kMaxInlinedInstructions = 200'000;

// Optimizes `words` in place. Returns false (and leaves `words` alone) when spirv-opt fails or
// its output does not validate; adds a diagnostic saying why.
bool optimizeSpirv(std::vector<uint32_t>& words, const std::string& path, std::vector<Diagnostic>& diagnostics);

}  // namespace pipette::frontend
