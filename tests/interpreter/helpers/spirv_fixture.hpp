// Test support: assembles SPIR-V text with SPIRV-Tools, decodes it, and runs a fragment
// module whose inputs are vec4s at locations 0 and 1 and whose output is a vec4 at
// location 0 (the standard preamble below), lane by lane.
#pragma once
#include <array>
#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "interpreter/batch.hpp"
#include "interpreter/module.hpp"

namespace pipette::test {

// Assembles and decodes; on failure returns null and puts the message in *error.
std::shared_ptr<const interp::Module> assembleModule(const std::string& text, std::string* error);

// The standard fragment preamble: types %void %bool %f32 %i32 %u32 %v2f %v3f %v4f %v4i %v4u
// %v4b %v2b %m4 %m3 %v3m (mat3 columns), pointer types, inputs %in0 %in1 (vec4, locations
// 0, 1), output %out0 (vec4), GLSL.std.450 as %std. `declarations` go after the preamble,
// `body` inside main (its OpVariables hoisted first)'s entry block after %a = load %in0 and %b = load %in1; it must store
// to %out0 and end with OpReturn (or its own terminator and blocks).
std::string fragmentModule(const std::string& declarations, const std::string& body);

// fragmentModule() assembled and decoded; a failure is a test failure (and null).
std::shared_ptr<const interp::Module> buildFragment(const std::string& declarations, const std::string& body);

using Vec4 = std::array<float, 4>;

struct LaneRun {
  std::vector<Vec4> out;      // out0 per lane
  interp::RunResult result;
  interp::LaneMask discarded = 0;
};

// Runs `module` with in0[l] = a[l], in1[l] = b[l] for every lane (missing lanes repeat the
// last given value).
LaneRun runLanes(const std::shared_ptr<const interp::Module>& module, const std::vector<Vec4>& a,
                 const std::vector<Vec4>& b, interp::LaneMask lanes = interp::kAllLanes);

// Word `index` of the batch variable at `offset` (component c of lane l is c * kLanes + l) as a
// float, and back: the register file holds words, read and written as such (batch.hpp).
inline float floatAt(const interp::Batch& batch, uint32_t offset, uint32_t index) {
  return std::bit_cast<float>(batch.words(offset)[index]);
}
inline void setFloatAt(interp::Batch& batch, uint32_t offset, uint32_t index, float value) {
  batch.words(offset)[index] = std::bit_cast<uint32_t>(value);
}

}  // namespace pipette::test
