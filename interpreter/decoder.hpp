// Internal to the interpreter: the state of decoding one SPIR-V binary into a Module, and
// the interface by which each opcode family (ops_*.cpp) lowers its instructions into
// decoded Instructions with resolved register offsets.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include <spirv/unified1/spirv.hpp>

#include "interpreter/module.hpp"

namespace pipette::interp {

// Memory no instruction can write while a batch runs: stage inputs, uniforms, samplers.
inline bool readOnlyStorage(uint32_t storageClass) {
  switch (static_cast<spv::StorageClass>(storageClass)) {
    case spv::StorageClassInput: case spv::StorageClassUniform:
    case spv::StorageClassUniformConstant: case spv::StorageClassPushConstant:
      return true;
    default:
      return false;
  }
}

// One instruction as it stands in the binary: w[0] is the opcode word, operands follow.
struct RawInstruction {
  spv::Op op = spv::OpNop;
  const uint32_t* w = nullptr;
  uint32_t wordCount = 0;
  uint32_t sourceLine = 0;  // Module::lines index in force at this instruction
  uint32_t operand(uint32_t i) const { return i < wordCount ? w[i] : 0; }
};

constexpr uint32_t kNoReg = ~0u;

class Decoder {
 public:
  explicit Decoder(Module& m) : m_(m) {}

  Module& module() { return m_; }
  const Type& type(uint32_t typeId) const { return m_.types[typeId]; }
  uint32_t typeOf(uint32_t id) const { return m_.typeOfId[id]; }
  uint32_t wordsOf(uint32_t id) const { return m_.types[m_.typeOfId[id]].words; }
  ScalarKind scalarOf(uint32_t id) const { return m_.types[m_.typeOfId[id]].scalar; }

  // Register of a value id; allocates one on first use for a result.
  uint32_t reg(uint32_t id);
  uint32_t allocate(uint32_t words);  // words per lane; returns a register offset
  uint32_t defineResult(uint32_t typeId, uint32_t id);  // records type, allocates register

  // Pointers whose target is known when decoding: variables and constant access chains.
  std::optional<uint32_t> staticPointer(uint32_t id) const;
  void setStaticPointer(uint32_t id, uint32_t offset) { staticPtr_[id] = offset; }
  // A pointer's pointee type id.
  uint32_t pointeeType(uint32_t pointerId) const {
    return m_.types[m_.typeOfId[pointerId]].element;
  }
  uint32_t constantValue(uint32_t id, bool* isConstant) const;

  Instruction& emit(const RawInstruction& ri, Handler h, uint32_t result = 0);
  uint32_t addExtra(std::span<const uint32_t> values);
  uint32_t addExtra(uint32_t value) { return addExtra(std::span<const uint32_t>(&value, 1)); }

  bool failed() const { return error_.has_value(); }
  void refuse(const RawInstruction& ri, std::string message);
  std::optional<ModuleLoadError>& error() { return error_; }

  // Decorations by target id, and by (struct type id, member index).
  struct Decoration { uint32_t kind; uint32_t value; };
  std::unordered_map<uint32_t, std::vector<Decoration>> decorations;
  std::unordered_map<uint64_t, std::vector<Decoration>> memberDecorations;
  std::optional<uint32_t> decoration(uint32_t id, spv::Decoration kind) const;
  std::optional<uint32_t> memberDecoration(uint32_t typeId, uint32_t member,
                                           spv::Decoration kind) const;
  bool hasDecoration(uint32_t id, spv::Decoration kind) const {
    return decoration(id, kind).has_value();
  }

  uint32_t glslStd450Set = ~0u;  // OpExtInstImport id of GLSL.std.450
  std::vector<uint32_t> ignoredExtSets;  // NonSemantic.* imports: their OpExtInst are no-ops
  std::unordered_map<uint32_t, uint32_t> functionIndexById;
  std::unordered_map<uint64_t, std::string> memberNames;  // (type << 32 | member) -> name
  std::unordered_map<uint32_t, std::vector<uint32_t>> constWords;  // constant id -> its words

  // How many times each id is an operand in the function bodies, counting every operand word
  // (a literal that happens to equal an id counts too, which only errs on the safe side).
  std::vector<uint32_t> uses;

  // Set per decoded function body, and per block: its first instruction in Module::instructions.
  uint32_t currentFunction = 0;
  uint32_t currentBlock = 0;  // function-relative index of the block being lowered
  // Stores may be forwarded (ops_memory.cpp): the body is the entry point's and has a single
  // return, so no lane leaves it while others still run (discarded lanes write nothing).
  bool forwardStores = false;
  uint32_t blockStart = 0;
  std::unordered_map<uint32_t, uint32_t> blockIndexByLabel;  // function-relative

  // For the debug side table: the raw instructions being decoded, and for each emitted
  // Instruction the raw instruction it came from (an index into them), its function and block.
  std::span<const RawInstruction> raw;
  struct Origin { uint32_t raw, function, block; };
  std::vector<Origin> origins;  // parallel to Module::instructions

 private:
  Module& m_;
  std::unordered_map<uint32_t, uint32_t> staticPtr_;
  std::optional<ModuleLoadError> error_;
};

// Each opcode family lowers the instructions it owns; returns false if `ri` is not its own.
bool lowerArithmetic(Decoder& d, const RawInstruction& ri);
bool lowerLogic(Decoder& d, const RawInstruction& ri);
bool lowerConversion(Decoder& d, const RawInstruction& ri);
bool lowerComposite(Decoder& d, const RawInstruction& ri);
Handler concatenateHandler();  // OpCompositeConstruct's, for store forwarding (ops_memory.cpp)
bool lowerMemory(Decoder& d, const RawInstruction& ri);
bool lowerDerivative(Decoder& d, const RawInstruction& ri);
bool lowerImage(Decoder& d, const RawInstruction& ri);
bool lowerGlslStd450(Decoder& d, const RawInstruction& ri);
bool lowerMiscellaneous(Decoder& d, const RawInstruction& ri);

// The SPIR-V name of an opcode ("OpFAdd"), for messages.
const char* opcodeName(uint32_t opcode);

}  // namespace pipette::interp
