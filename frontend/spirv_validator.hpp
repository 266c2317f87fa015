// SPIRV-Tools validation of what glslang (or spirv-opt) produced. A failure is Pipette's bug,
// not the student's, so it comes back as an "internal error" diagnostic rather than a crash.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "frontend/diagnostic.hpp"

namespace pipette::frontend {

// True when a struct type holds an image or sampler, as glslang's default uniform block does for
// `struct S { sampler2D tex; ... }; uniform S s;`. Vulkan forbids such structs
// (VUID-StandaloneSpirv-None-04667), OpenGL SPIR-V allows them, and the interpreter runs them:
// a sampler is a one-word handle wherever it sits.
bool structsHoldOpaqueTypes(std::span<const uint32_t> words);

// Validates for Vulkan 1.0 (SPIR-V 1.0) rules, the environment glslang targets, or for OpenGL 4.5
// rules when structsHoldOpaqueTypes(); nullopt when valid.
std::optional<Diagnostic> validateSpirv(std::span<const uint32_t> words, const std::string& path);

// Validates for OpenGL 4.5 (GL_ARB_gl_spirv) rules, which allow OriginLowerLeft: the check that
// runs on the words the frontend finally hands out.
std::optional<Diagnostic> validateSpirvForOpenGl(std::span<const uint32_t> words, const std::string& path);

// A SPIR-V file given by the user (`pipette compile --spirv`): why `bytes` are not a module
// Pipette can load (empty, not whole words, wrong magic number, cut short, or failing the
// validator, whose messages name the word), or nothing, with the module in `words`.
std::optional<std::string> spirvModuleProblem(std::span<const uint8_t> bytes, std::vector<uint32_t>& words);

}  // namespace pipette::frontend
