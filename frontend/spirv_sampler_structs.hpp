// Repairs the SPIR-V glslang 12 makes for structs with sampler members under relaxed Vulkan rules.
// Such a struct in the default uniform block keeps the whole block in UniformConstant storage
// (valid under OpenGL rules, see spirv_validator.hpp), and glslang declares the struct twice:
// with the block's Offset/ArrayStride/MatrixStride decorations for the block member, and bare
// for `in S` parameters, which it passes by pointer since samplers cannot be copied. A call
// then hands a pointer to the one to a parameter of the other, which no validator accepts.
#pragma once
#include <cstdint>
#include <vector>

namespace pipette::frontend {

// Makes each such pair of struct (and array) types one type: the earlier declaration, so no
// forward reference appears, takes the layout decorations of the later one; pointer and
// function types that become identical are merged in turn. Only types reached through a call
// whose argument and parameter types differ are touched. Returns false, leaving `words` as
// they were, when there is nothing to repair or the two types are not the same GLSL struct.
bool mergeSamplerStructTwins(std::vector<uint32_t>& words);

}  // namespace pipette::frontend
