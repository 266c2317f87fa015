// The few SPIR-V tables reflection needs, parsed straight from the words: names, decorations,
// types, constants, global variables, the entry point and which variables the code touches.
// Small on purpose; the interpreter has its own full decoder. Opcode, decoration and storage
// class numbers are SPIRV-Headers' (spv::OpTypeFloat, spv::DecorationLocation, ...).
#pragma once
#include <cstdint>
#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

#include <spirv/unified1/spirv.hpp>

namespace pipette::frontend {

struct SpirvType {
  uint32_t op = 0;           // spv::OpType...
  uint32_t width = 0;        // int/float bits
  bool isSigned = false;
  uint32_t element = 0;      // vector component, matrix column, array element, pointee, image of sampled image
  uint32_t count = 0;        // vector size, matrix columns, array length (0 for runtime arrays)
  uint32_t storageClass = 0; // pointers
  std::vector<uint32_t> members;
  uint32_t dim = 0, depth = 0, arrayed = 0, multisampled = 0;  // images
};

using DecorationMap = std::map<uint32_t, std::vector<uint32_t>>;  // decoration -> literal operands

struct SpirvVariable {
  uint32_t id = 0;
  uint32_t pointerType = 0;
  uint32_t storageClass = 0;
};

class SpirvInfo {
 public:
  explicit SpirvInfo(std::span<const uint32_t> words);

  bool valid = false;  // false when the words are not SPIR-V (bad magic or truncated)
  std::map<uint32_t, std::string> names;
  std::map<std::pair<uint32_t, uint32_t>, std::string> memberNames;
  std::map<uint32_t, DecorationMap> decorations;
  std::map<std::pair<uint32_t, uint32_t>, DecorationMap> memberDecorations;
  std::map<uint32_t, SpirvType> types;
  std::map<uint32_t, uint32_t> constants;  // 32-bit scalar constants
  std::vector<SpirvVariable> variables;    // module-scope variables, in order
  uint32_t executionModel = 0;
  std::string entryPointName;
  std::vector<uint32_t> interface;
  std::set<uint32_t> executionModes;
  std::string sourceFile;
  std::set<uint32_t> usedVariables;                   // loaded, stored, copied, passed or indexed
  std::map<uint32_t, std::set<uint32_t>> usedMembers;  // block variable -> member indices reached

  const SpirvType* type(uint32_t id) const;
  const std::vector<uint32_t>* decoration(uint32_t id, uint32_t decoration) const;
  const std::vector<uint32_t>* memberDecoration(uint32_t type, uint32_t member, uint32_t decoration) const;
  std::string name(uint32_t id) const;
  std::string memberName(uint32_t type, uint32_t member) const;

 private:
  void readInstruction(uint32_t op, std::span<const uint32_t> operands);
  void readType(uint32_t op, std::span<const uint32_t> operands);
  void noteUse(uint32_t op, std::span<const uint32_t> operands);
  std::map<uint32_t, std::string> strings_;
  uint32_t sourceFileId_ = 0;
};

// A literal string operand (UTF-8, NUL-terminated, packed little-endian in words).
std::string readLiteralString(std::span<const uint32_t> words, size_t* wordsUsed = nullptr);

}  // namespace pipette::frontend
