// The resource limits of real GPUs that glslang does not enforce: varying components, default
// uniform block components and sampler units a stage uses. Past what OpenGL guarantees, a warning
// (the shader fails on some GPUs); past what any desktop GPU offers, an error (it fails on all).
#pragma once
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/reflection.hpp"
#include "frontend/shader_source.hpp"

namespace pipette::frontend {

struct ImplementationLimit {
  const char* name;     // the GL query, "GL_MAX_VARYING_COMPONENTS"
  int guaranteed;       // the minimum OpenGL 3.3 requires of every implementation
  int largestGpu;       // the largest value of current desktop drivers (NVIDIA, AMD, Mesa)
};

inline constexpr ImplementationLimit kVaryingComponents{"GL_MAX_VARYING_COMPONENTS", 60, 128};
inline constexpr ImplementationLimit kUniformComponents{"GL_MAX_*_UNIFORM_COMPONENTS", 1024, 16384};
inline constexpr ImplementationLimit kTextureUnits{"GL_MAX_TEXTURE_IMAGE_UNITS", 16, 32};

// The warnings and errors for one compiled stage (`path` names it in the diagnostics).
std::vector<Diagnostic> checkImplementationLimits(const Reflection& reflection, ShaderStage stage, const std::string& path);

}  // namespace pipette::frontend
