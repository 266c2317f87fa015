// Internal to reflection: uniform and storage blocks flattened to leaves, and samplers.
#pragma once
#include "frontend/reflection.hpp"
#include "frontend/spirv_info.hpp"

namespace pipette::frontend {

void addUniformBlocks(const SpirvInfo& info, Reflection& reflection);
void addSamplers(const SpirvInfo& info, Reflection& reflection);

}  // namespace pipette::frontend
