// decodeModule(): reads a SPIR-V binary once into an immutable Module. This file owns the
// module-level pass (capabilities, entry point, debug names and lines, decorations, types,
// constants, global variables); function bodies are lowered by decode_functions.cpp.
#define SPV_ENABLE_UTILITY_CODE
#include <algorithm>
#include <cstring>

#include "interpreter/decode_internal.hpp"
#include "interpreter/decoder.hpp"

namespace pipette::interp {

// ---- Decoder helpers -------------------------------------------------------------------

uint32_t Decoder::allocate(uint32_t words) {
  // Keep every register 16-word aligned (64 bytes) so lane loops start on a cache line.
  uint32_t offset = m_.registerWords;
  uint64_t next = uint64_t(m_.registerWords) + uint64_t(std::max<uint32_t>(words, 1)) * kLanes;
  // Saturate far below 2^32: decodeModule() refuses such a module once decoding ends.
  m_.registerWords = static_cast<uint32_t>(std::min<uint64_t>(next, 1ull << 31));
  return offset;
}

uint32_t Decoder::reg(uint32_t id) {
  if (id >= m_.regOf.size()) return kNoReg;
  if (m_.regOf[id] == kNoReg) {
    const Type& t = m_.types[m_.typeOfId[id]];
    m_.regOf[id] = allocate(t.kind == TypeKind::Pointer ? 1 : t.words);
  }
  return m_.regOf[id];
}

uint32_t Decoder::defineResult(uint32_t typeId, uint32_t id) {
  m_.typeOfId[id] = typeId;
  return reg(id);
}

std::optional<uint32_t> Decoder::staticPointer(uint32_t id) const {
  auto it = staticPtr_.find(id);
  if (it == staticPtr_.end()) return std::nullopt;
  return it->second;
}

uint32_t Decoder::constantValue(uint32_t id, bool* isConstant) const {
  auto it = constWords.find(id);
  *isConstant = it != constWords.end() && !it->second.empty();
  return *isConstant ? it->second[0] : 0;
}

Instruction& Decoder::emit(const RawInstruction& ri, Handler h, uint32_t result) {
  Instruction in;
  in.handler = h;
  in.result = result;
  in.opcode = static_cast<uint16_t>(ri.op);
  in.sourceLine = ri.sourceLine;
  bool hasResult = false, hasType = false;
  spv::HasResultAndType(ri.op, &hasResult, &hasType);
  if (hasResult) in.resultId = ri.operand(hasType ? 2 : 1);
  m_.instructions.push_back(in);
  const bool fromBinary = !raw.empty() && &ri >= raw.data() && &ri < raw.data() + raw.size();
  origins.push_back({fromBinary ? static_cast<uint32_t>(&ri - raw.data()) : ~0u, currentFunction, currentBlock});
  return m_.instructions.back();
}

uint32_t Decoder::addExtra(std::span<const uint32_t> values) {
  uint32_t at = static_cast<uint32_t>(m_.extra.size());
  m_.extra.insert(m_.extra.end(), values.begin(), values.end());
  return at;
}

void Decoder::refuse(const RawInstruction& ri, std::string message) {
  if (error_) return;
  ModuleLoadError e;
  e.message = std::move(message);
  if (ri.sourceLine < m_.lines.size()) e.where = m_.lines[ri.sourceLine];
  std::string where = m_.describeLine(ri.sourceLine);
  if (!where.empty()) e.message = where + ": " + e.message;
  error_ = e;
}

std::optional<uint32_t> Decoder::decoration(uint32_t id, spv::Decoration kind) const {
  auto it = decorations.find(id);
  if (it == decorations.end()) return std::nullopt;
  for (const Decoration& d : it->second)
    if (d.kind == static_cast<uint32_t>(kind)) return d.value;
  return std::nullopt;
}

std::optional<uint32_t> Decoder::memberDecoration(uint32_t typeId, uint32_t member,
                                                  spv::Decoration kind) const {
  auto it = memberDecorations.find((uint64_t(typeId) << 32) | member);
  if (it == memberDecorations.end()) return std::nullopt;
  for (const Decoration& d : it->second)
    if (d.kind == static_cast<uint32_t>(kind)) return d.value;
  return std::nullopt;
}

// ---- Module-level instructions -------------------------------------------------------

namespace {

bool supportedCapability(uint32_t cap) {
  switch (static_cast<spv::Capability>(cap)) {
    case spv::CapabilityMatrix:
    case spv::CapabilityShader:
    case spv::CapabilityClipDistance:
    case spv::CapabilityCullDistance:
    case spv::CapabilitySampled1D:
    case spv::CapabilityImage1D:
    case spv::CapabilitySampledRect:
    case spv::CapabilityImageRect:
    case spv::CapabilitySampledCubeArray:
    case spv::CapabilityImageQuery:
    case spv::CapabilityDerivativeControl:
    case spv::CapabilityInterpolationFunction:
    case spv::CapabilityDemoteToHelperInvocation:
    case spv::CapabilityDrawParameters:
    case spv::CapabilityMultiView:
    case spv::CapabilitySampleRateShading:
    case spv::CapabilityImageGatherExtended:
    case spv::CapabilityMinLod:
      return true;
    default:
      return false;
  }
}

std::string literalString(const RawInstruction& ri, uint32_t firstWord) {
  std::string s;
  for (uint32_t i = firstWord; i < ri.wordCount; ++i) {
    for (int b = 0; b < 4; ++b) {
      char c = static_cast<char>((ri.w[i] >> (8 * b)) & 0xff);
      if (!c) return s;
      s += c;
    }
  }
  return s;
}

}  // namespace

void ModuleDecoder::decodeHeaderInstruction(const RawInstruction& ri) {
  Module& m = d_.module();
  switch (ri.op) {
    case spv::OpCapability:
      if (!supportedCapability(ri.operand(1)))
        d_.refuse(ri, "the shader needs SPIR-V capability " + std::to_string(ri.operand(1)) +
                          " (" + capabilityName(ri.operand(1)) +
                          "), which Pipette does not implement");
      break;
    case spv::OpExtInstImport: {
      std::string name = literalString(ri, 2);
      if (name == "GLSL.std.450") d_.glslStd450Set = ri.operand(1);
      else if (name.rfind("NonSemantic.", 0) == 0) d_.ignoredExtSets.push_back(ri.operand(1));
      else d_.refuse(ri, "extended instruction set '" + name + "' is not implemented");
      break;
    }
    case spv::OpEntryPoint: {
      if (entryFound_) break;
      uint32_t model = ri.operand(1);
      if (model != spv::ExecutionModelVertex && model != spv::ExecutionModelFragment) break;
      entryFound_ = true;
      m.stage = model == spv::ExecutionModelVertex ? Stage::Vertex : Stage::Fragment;
      entryId_ = ri.operand(2);
      m.entryName = literalString(ri, 3);
      break;
    }
    case spv::OpExecutionMode:
      if (ri.operand(1) != entryId_) break;
      if (ri.operand(2) == spv::ExecutionModeOriginUpperLeft) m.originUpperLeft = true;
      if (ri.operand(2) == spv::ExecutionModeDepthReplacing) m.writesFragDepth = true;
      if (ri.operand(2) == spv::ExecutionModeEarlyFragmentTests) m.earlyFragmentTests = true;
      break;
    case spv::OpName:
      if (ri.operand(1) < m.names.size()) m.names[ri.operand(1)] = literalString(ri, 2);
      break;
    case spv::OpMemberName:
      d_.memberNames[(uint64_t(ri.operand(1)) << 32) | ri.operand(2)] = literalString(ri, 3);
      break;
    case spv::OpDecorate:
      d_.decorations[ri.operand(1)].push_back({ri.operand(2), ri.operand(3)});
      break;
    case spv::OpMemberDecorate:
      d_.memberDecorations[(uint64_t(ri.operand(1)) << 32) | ri.operand(2)].push_back(
          {ri.operand(3), ri.operand(4)});
      break;
    default:
      break;
  }
}

uint32_t ModuleDecoder::fileIndex(uint32_t stringId) {
  Module& m = d_.module();
  auto it = fileIndexByString_.find(stringId);
  if (it != fileIndexByString_.end()) return it->second;
  uint32_t index = static_cast<uint32_t>(m.sourceFiles.size());
  m.sourceFiles.push_back(stringById_.count(stringId) ? stringById_[stringId] : "");
  fileIndexByString_[stringId] = index;
  return index;
}

uint32_t ModuleDecoder::lineIndex(uint32_t file, uint32_t line, uint32_t column) {
  uint64_t key = (uint64_t(file) << 48) ^ (uint64_t(line) << 20) ^ column;
  auto it = lineIndexByKey_.find(key);
  if (it != lineIndexByKey_.end()) return it->second;
  Module& m = d_.module();
  uint32_t index = static_cast<uint32_t>(m.lines.size());
  m.lines.push_back({file, line, column});
  lineIndexByKey_[key] = index;
  return index;
}

// Splits the binary into instructions and tags each with the OpLine in force.
bool ModuleDecoder::splitInstructions(std::span<const uint32_t> words) {
  Module& m = d_.module();
  RawInstruction header;
  if (words.size() < 5 || words[0] != spv::MagicNumber) {
    d_.refuse(header, "not a SPIR-V binary (bad magic number or truncated header)");
    return false;
  }
  uint32_t bound = words[3];
  if (bound > (1u << 22)) {
    d_.refuse(header, "SPIR-V id bound " + std::to_string(bound) + " is absurdly large");
    return false;
  }
  m.types.assign(bound, Type{});
  m.names.assign(bound, "");
  m.regOf.assign(bound, kNoReg);
  m.typeOfId.assign(bound, 0);
  m.lines.assign(1, SourceLine{});

  uint32_t currentLine = 0;
  for (size_t at = 5; at < words.size();) {
    uint32_t count = words[at] >> 16;
    if (count == 0 || at + count > words.size()) {
      d_.refuse(header, "malformed SPIR-V: instruction at word " + std::to_string(at) +
                            " runs past the end of the binary");
      return false;
    }
    RawInstruction ri;
    ri.op = static_cast<spv::Op>(words[at] & 0xffff);
    ri.w = words.data() + at;
    ri.wordCount = count;
    if (ri.op == spv::OpString) stringById_[ri.operand(1)] = literalString(ri, 2);
    if (ri.op == spv::OpLine) {
      currentLine = lineIndex(fileIndex(ri.operand(1)), ri.operand(2), ri.operand(3));
    } else if (ri.op == spv::OpNoLine || ri.op == spv::OpFunctionEnd) {
      currentLine = 0;
    }
    ri.sourceLine = currentLine;
    bool hasResult = false, hasType = false;
    spv::HasResultAndType(ri.op, &hasResult, &hasType);
    uint32_t needed = (hasType ? 1 : 0) + (hasResult ? 1 : 0);
    if (count <= needed || (hasType && ri.w[1] >= bound) ||
        (hasResult && ri.w[hasType ? 2 : 1] >= bound)) {
      d_.refuse(ri, std::string("malformed SPIR-V: ") + opcodeName(ri.op) +
                        " has a missing or out-of-bounds id");
      return false;
    }
    if (hasType && hasResult) m.typeOfId[ri.w[2]] = ri.w[1];
    raw_.push_back(ri);
    at += count;
  }
  return true;
}

void ModuleDecoder::countUses(std::span<const RawInstruction> body, uint32_t bound) {
  d_.uses.assign(bound, 0);
  for (const RawInstruction& ri : body) {
    bool hasResult = false, hasType = false;
    spv::HasResultAndType(ri.op, &hasResult, &hasType);
    const uint32_t first = 1 + (hasType ? 1 : 0) + (hasResult ? 1 : 0);
    for (uint32_t i = first; i < ri.wordCount; ++i)
      if (ri.w[i] < bound) ++d_.uses[ri.w[i]];
  }
}

DecodeResult ModuleDecoder::run(std::span<const uint32_t> words) {
  Module& m = d_.module();
  DecodeResult result;
  if (splitInstructions(words)) {
    size_t firstFunction = raw_.size();
    for (size_t i = 0; i < raw_.size(); ++i)
      if (raw_[i].op == spv::OpFunction) {
        firstFunction = i;
        break;
      }
    for (size_t i = 0; i < firstFunction && !d_.failed(); ++i) {
      decodeHeaderInstruction(raw_[i]);
      decodeTypeOrConstant(raw_[i]);
    }
    if (!d_.failed() && !entryFound_)
      d_.refuse(RawInstruction{}, "the module has no vertex or fragment entry point");
    for (size_t i = 0; i < firstFunction && !d_.failed(); ++i)
      if (raw_[i].op == spv::OpVariable) decodeGlobalVariable(raw_[i]);
    d_.raw = raw_;
    if (!d_.failed()) {
      countUses(std::span<const RawInstruction>(raw_).subspan(firstFunction), words[3]);
      decodeFunctions(std::span<const RawInstruction>(raw_).subspan(firstFunction));
    }
    if (!d_.failed()) {
      auto it = d_.functionIndexById.find(entryId_);
      if (it == d_.functionIndexById.end()) d_.refuse(RawInstruction{}, "entry point function missing");
      else m.entryFunction = it->second;
    }
    if (!d_.failed()) finishInterface();
    // Every batch holds kLanes copies of every value and variable: bound the total so an
    // absurd array fails here with a message instead of exhausting memory per thread.
    constexpr uint64_t kMaxRegisterBytes = 256ull << 20;
    if (!d_.failed() && uint64_t(m.registerWords) * 4 > kMaxRegisterBytes)
      d_.refuse(RawInstruction{}, "the shader's variables need " +
                                      std::to_string(uint64_t(m.registerWords) * 4 / kLanes >> 10) +
                                      " KiB per invocation (very large arrays?); Pipette's limit is " +
                                      std::to_string((kMaxRegisterBytes / kLanes) >> 10) + " KiB");
  }
  if (!d_.failed()) buildDebugInfo();
  if (d_.failed()) {
    result.error = d_.error();
  } else {
    result.module = std::shared_ptr<const Module>(std::move(module_));
  }
  return result;
}

DecodeResult decodeModule(std::span<const uint32_t> words) {
  ModuleDecoder decoder;
  return decoder.run(words);
}

}  // namespace pipette::interp
