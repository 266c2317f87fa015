// GLSL-style descriptions of SPIR-V types for reflection: scalar kind, vector/matrix shape,
// the GLSL spelling ("vec3", "mat2x3", "sampler2DShadow"), and array levels.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "frontend/reflection.hpp"
#include "frontend/spirv_info.hpp"

namespace pipette::frontend {

struct TypeLeaf {
  ScalarKind kind = ScalarKind::Unknown;
  int components = 1;  // vector size, matrix rows
  int columns = 1;     // matrix columns
  std::string typeName;
};

ScalarKind scalarKindOf(const SpirvInfo& info, uint32_t typeId);
// A non-array type's shape and name.
TypeLeaf leafOf(const SpirvInfo& info, uint32_t typeId);
// Strips array levels; returns the element type and appends the sizes, outermost first (0 = runtime).
uint32_t stripArrays(const SpirvInfo& info, uint32_t typeId, std::vector<uint32_t>& sizes);
std::string arraySuffix(const std::vector<uint32_t>& sizes);  // "[8]", "[2][3]"
std::string samplerTypeName(const SpirvInfo& info, const SpirvType& image);

}  // namespace pipette::frontend
