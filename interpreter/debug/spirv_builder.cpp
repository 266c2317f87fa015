// A minimal SPIR-V writer: words in the order the specification lays a module out (header,
// capabilities, imports, memory model, entry point, execution mode, decorations, types and
// constants and globals, functions).
#include "interpreter/debug/spirv_builder.hpp"

namespace pipette::interp::debug {

namespace {

void appendString(std::vector<uint32_t>& words, const std::string& s) {
  for (size_t i = 0; i <= s.size(); i += 4) {
    uint32_t w = 0;
    for (size_t b = 0; b < 4 && i + b < s.size(); ++b) w |= uint32_t(uint8_t(s[i + b])) << (8 * b);
    words.push_back(w);
  }
}

}  // namespace

SpirvBuilder::SpirvBuilder() : glslStd450_(next_++) {}

void SpirvBuilder::append(std::vector<uint32_t>& out, spv::Op op, std::initializer_list<uint32_t> operands) {
  out.push_back(uint32_t(operands.size() + 1) << 16 | uint32_t(op));
  out.insert(out.end(), operands.begin(), operands.end());
}

void SpirvBuilder::append(std::vector<uint32_t>& out, spv::Op op, const std::vector<uint32_t>& operands) {
  out.push_back(uint32_t(operands.size() + 1) << 16 | uint32_t(op));
  out.insert(out.end(), operands.begin(), operands.end());
}

std::string SpirvBuilder::typeKey(const GlslType& t) const {
  std::string key = t.name;
  if (t.kind == GlslType::Kind::Struct)
    for (size_t i = 0; i < t.members.size(); ++i) key += "|" + t.memberNames[i] + ":" + typeKey(t.members[i]);
  return key;
}

uint32_t SpirvBuilder::type(const GlslType& t) {
  const std::string key = typeKey(t);
  auto it = types_.find(key);
  if (it != types_.end()) return it->second;
  uint32_t id = 0;
  switch (t.kind) {
    case GlslType::Kind::Scalar:
      id = next_++;
      if (t.scalar == ScalarKind::Bool) append(globals_, spv::OpTypeBool, {id});
      else if (t.scalar == ScalarKind::Float) append(globals_, spv::OpTypeFloat, {id, 32});
      else append(globals_, spv::OpTypeInt, {id, 32, t.scalar == ScalarKind::Int ? 1u : 0u});
      break;
    case GlslType::Kind::Vector: case GlslType::Kind::Matrix: {
      const uint32_t element = type(t.element());
      id = next_++;
      append(globals_, t.kind == GlslType::Kind::Vector ? spv::OpTypeVector : spv::OpTypeMatrix, {id, element, t.count});
      break;
    }
    case GlslType::Kind::Array: {
      const uint32_t element = type(t.element());
      const uint32_t length = constantScalar(ScalarKind::UInt, t.count);
      id = next_++;
      append(globals_, spv::OpTypeArray, {id, element, length});
      break;
    }
    case GlslType::Kind::Struct: {
      std::vector<uint32_t> operands;
      for (const GlslType& m : t.members) operands.push_back(type(m));
      id = next_++;
      operands.insert(operands.begin(), id);
      append(globals_, spv::OpTypeStruct, operands);
      break;
    }
    default:
      id = next_++;
      append(globals_, spv::OpTypeVoid, {id});
      break;
  }
  types_[key] = id;
  return id;
}

uint32_t SpirvBuilder::pointerType(spv::StorageClass storage, uint32_t pointee) {
  const std::string key = "*" + std::to_string(storage) + ":" + std::to_string(pointee);
  auto it = types_.find(key);
  if (it != types_.end()) return it->second;
  const uint32_t id = next_++;
  append(globals_, spv::OpTypePointer, {id, uint32_t(storage), pointee});
  types_[key] = id;
  return id;
}

uint32_t SpirvBuilder::constant(const GlslType& t, std::span<const uint32_t> words) {
  const uint32_t typeId = type(t);
  if (t.kind == GlslType::Kind::Scalar) {
    const uint32_t id = next_++;
    if (t.scalar == ScalarKind::Bool) append(globals_, words[0] ? spv::OpConstantTrue : spv::OpConstantFalse, {typeId, id});
    else append(globals_, spv::OpConstant, {typeId, id, words[0]});
    return id;
  }
  std::vector<uint32_t> parts;
  if (t.kind == GlslType::Kind::Struct) {
    for (size_t i = 0; i < t.members.size(); ++i)
      parts.push_back(constant(t.members[i], words.subspan(t.memberOffsets[i], t.members[i].words)));
  } else {
    const GlslType& e = t.element();
    for (uint32_t i = 0; i < t.count; ++i) parts.push_back(constant(e, words.subspan(i * e.words, e.words)));
  }
  const uint32_t id = next_++;
  parts.insert(parts.begin(), {typeId, id});
  append(globals_, spv::OpConstantComposite, parts);
  return id;
}

uint32_t SpirvBuilder::op(spv::Op opcode, uint32_t resultType, std::initializer_list<uint32_t> operands) {
  return op(opcode, resultType, std::vector<uint32_t>(operands));
}

uint32_t SpirvBuilder::op(spv::Op opcode, uint32_t resultType, const std::vector<uint32_t>& operands) {
  const uint32_t id = next_++;
  std::vector<uint32_t> all = {resultType, id};
  all.insert(all.end(), operands.begin(), operands.end());
  append(body_, opcode, all);
  return id;
}

void SpirvBuilder::opWithoutResult(spv::Op opcode, std::initializer_list<uint32_t> operands) {
  append(body_, opcode, operands);
}

uint32_t SpirvBuilder::ext(uint32_t resultType, uint32_t glslStd450, const std::vector<uint32_t>& operands) {
  std::vector<uint32_t> all = {glslStd450_, glslStd450};
  all.insert(all.end(), operands.begin(), operands.end());
  return op(spv::OpExtInst, resultType, all);
}

uint32_t SpirvBuilder::localVariable(uint32_t valueType) {
  const uint32_t pointer = pointerType(spv::StorageClassFunction, valueType);
  const uint32_t id = next_++;
  append(locals_, spv::OpVariable, {pointer, id, uint32_t(spv::StorageClassFunction)});
  return id;
}

std::vector<uint32_t> SpirvBuilder::finish(uint32_t valueType, uint32_t value) {
  const uint32_t output = next_++, main = next_++, label = next_++;
  const uint32_t outputPointer = pointerType(spv::StorageClassOutput, valueType);
  append(globals_, spv::OpVariable, {outputPointer, output, uint32_t(spv::StorageClassOutput)});
  const uint32_t voidType = next_++, functionType = next_++;
  append(globals_, spv::OpTypeVoid, {voidType});
  append(globals_, spv::OpTypeFunction, {functionType, voidType});

  std::vector<uint32_t> words = {spv::MagicNumber, 0x00010000, 0, next_, 0};
  append(words, spv::OpCapability, {uint32_t(spv::CapabilityShader)});
  std::vector<uint32_t> import = {glslStd450_};
  appendString(import, "GLSL.std.450");
  append(words, spv::OpExtInstImport, import);
  append(words, spv::OpMemoryModel, {uint32_t(spv::AddressingModelLogical), uint32_t(spv::MemoryModelGLSL450)});
  std::vector<uint32_t> entry = {uint32_t(spv::ExecutionModelFragment), main};
  appendString(entry, "main");
  entry.push_back(output);
  append(words, spv::OpEntryPoint, entry);
  append(words, spv::OpExecutionMode, {main, uint32_t(spv::ExecutionModeOriginUpperLeft)});
  append(words, spv::OpDecorate, {output, uint32_t(spv::DecorationLocation), 0});
  words.insert(words.end(), globals_.begin(), globals_.end());
  append(words, spv::OpFunction, {voidType, main, uint32_t(spv::FunctionControlMaskNone), functionType});
  append(words, spv::OpLabel, {label});
  words.insert(words.end(), locals_.begin(), locals_.end());
  words.insert(words.end(), body_.begin(), body_.end());
  append(words, spv::OpStore, {output, value});
  append(words, spv::OpReturn, {});
  append(words, spv::OpFunctionEnd, {});
  return words;
}

}  // namespace pipette::interp::debug
