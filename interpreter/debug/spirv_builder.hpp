// Writes a small SPIR-V module for the expression evaluator: a fragment entry point whose
// body computes one value from constants and stores it into an output. Decoding and running
// it on the engine computes the value exactly as a shader's instructions do (decision 1: SPIR-V
// is the only shader representation; the debugger has no second interpreter).
#pragma once
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include <spirv/unified1/spirv.hpp>

#include "interpreter/debug/glsl_type.hpp"

namespace pipette::interp::debug {

class SpirvBuilder {
 public:
  SpirvBuilder();

  uint32_t type(const GlslType& t);  // declared once per distinct type
  uint32_t boolType() { return type(GlslType::scalarOf(ScalarKind::Bool)); }
  uint32_t pointerType(spv::StorageClass storage, uint32_t pointee);
  uint32_t constant(const GlslType& t, std::span<const uint32_t> words);
  uint32_t constantScalar(ScalarKind kind, uint32_t word) { return constant(GlslType::scalarOf(kind), {&word, 1}); }

  // An instruction in the body: result = op(operands...); op() returns the result id.
  uint32_t op(spv::Op opcode, uint32_t resultType, std::initializer_list<uint32_t> operands);
  uint32_t op(spv::Op opcode, uint32_t resultType, const std::vector<uint32_t>& operands);
  void opWithoutResult(spv::Op opcode, std::initializer_list<uint32_t> operands);
  uint32_t ext(uint32_t resultType, uint32_t glslStd450, const std::vector<uint32_t>& operands);
  uint32_t localVariable(uint32_t valueType);  // a Function-storage variable; returns its id

  // The module, storing `value` (of `valueType`) into the output at location 0.
  std::vector<uint32_t> finish(uint32_t valueType, uint32_t value);

 private:
  static void append(std::vector<uint32_t>& out, spv::Op op, std::initializer_list<uint32_t> operands);
  static void append(std::vector<uint32_t>& out, spv::Op op, const std::vector<uint32_t>& operands);
  std::string typeKey(const GlslType& t) const;

  uint32_t next_ = 1;
  uint32_t glslStd450_ = 0;
  std::vector<uint32_t> globals_, locals_, body_;
  std::unordered_map<std::string, uint32_t> types_;
};

}  // namespace pipette::interp::debug
