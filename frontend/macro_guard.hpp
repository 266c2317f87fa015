// A guard against macro-expansion bombs: estimates, without expanding anything, how many tokens
// the preprocessor would produce, and refuses the source before glslang spends seconds and
// gigabytes on it.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "frontend/diagnostic.hpp"
#include "frontend/source_text.hpp"

namespace pipette::frontend {

inline constexpr uint64_t kMaxExpandedTokens = 1'000'000;

// An error at the use of the macro whose expansion passes kMaxExpandedTokens; else nullopt.
std::optional<Diagnostic> checkMacroExpansion(const SourceText& source, const std::string& path);

}  // namespace pipette::frontend
