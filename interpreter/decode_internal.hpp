// Internal to the interpreter: the passes of decodeModule() and the state they share.
// decode.cpp: instruction split, header, driver. decode_types.cpp: types and constants.
// decode_variables.cpp: global variables, interface lists, buffer layouts.
// decode_functions.cpp: function bodies, block order, terminators and phis.
#pragma once
#include <memory>
#include <span>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "interpreter/decoder.hpp"

namespace pipette::interp {

class ModuleDecoder {
 public:
  ModuleDecoder() : module_(std::make_unique<Module>()), d_(*module_) {}
  DecodeResult run(std::span<const uint32_t> words);

 private:
  bool splitInstructions(std::span<const uint32_t> words);
  void decodeHeaderInstruction(const RawInstruction& ri);
  uint32_t fileIndex(uint32_t stringId);
  uint32_t lineIndex(uint32_t file, uint32_t line, uint32_t column);

  // decode_types.cpp
  void decodeTypeOrConstant(const RawInstruction& ri);
  void decodeType(const RawInstruction& ri);
  void decodeImageType(const RawInstruction& ri, Type& t);
  void decodeConstant(const RawInstruction& ri);
  void finishStruct(uint32_t id);

  // decode_variables.cpp
  void decodeGlobalVariable(const RawInstruction& ri);
  void addInterfaceVariable(uint32_t varId, uint32_t offset, bool output);
  void addBufferVariable(uint32_t varId, uint32_t offset, uint32_t storageClass);
  void addImageVariable(uint32_t varId, uint32_t offset);
  void addImageSlots(ImageVariable v, uint32_t typeId, uint32_t offset);
  void addMemberSamplers(const RawInstruction& var, uint32_t typeId, uint32_t word, std::string& path);
  void addMemberSampler(const RawInstruction& var, uint32_t typeId, uint32_t word, const std::string& path);
  void layoutCopies(uint32_t typeId, uint32_t byteOffset, uint32_t word, uint32_t matrixStride,
                    bool rowMajor, BufferVariable& out);
  void finishInterface();

  // Decoder::uses for the function bodies (ids below `bound`).
  void countUses(std::span<const RawInstruction> body, uint32_t bound);

  // decode_functions.cpp
  void decodeFunctions(std::span<const RawInstruction> body);
  struct RawBlock {
    uint32_t label = 0;
    std::vector<const RawInstruction*> instructions;  // after OpLabel, including terminator
    uint32_t mergeLabel = 0, continueLabel = 0;
    std::vector<uint32_t> successors;
  };
  struct RawFunction {
    uint32_t id = 0, resultType = 0;
    std::vector<const RawInstruction*> parameters;
    std::vector<RawBlock> blocks;
  };
  std::vector<RawFunction> splitFunctions(std::span<const RawInstruction> body);
  // decode_parameters.cpp: which pointer parameters are passed as copies in a home register.
  void chooseParameterHomes(const std::vector<RawFunction>& functions);
  void declareFunction(const RawFunction& rf);
  std::vector<uint32_t> structuredOrder(const RawFunction& rf);
  void lowerFunction(const RawFunction& rf, uint32_t functionIndex);
  void skipResetsOfStoredVariables(const RawFunction& entry);
  void collectPhis(const RawFunction& rf);
  void lowerInstruction(const RawInstruction& ri);
  void lowerTerminator(const RawBlock& block, const RawInstruction& ri);
  uint32_t edgeCopies(uint32_t fromLabel, uint32_t toLabel);
  void checkRecursion();

  // decode_loads_in_place.cpp: loads that read their variable in place.
  void collectPointerRoots(const RawFunction& rf, uint32_t functionIndex);
  bool mayWrite(uint32_t written, uint32_t read) const;
  bool mayWriteRoot(const RawInstruction& ri, uint32_t read) const;
  void chooseLoadsInPlace(const RawBlock& block);
  bool lowerLoadInPlace(const RawInstruction& ri);

  // decode_debug_info.cpp
  void buildDebugInfo();

  std::unique_ptr<Module> module_;
  Decoder d_;
  std::vector<RawInstruction> raw_;
  bool entryFound_ = false;
  uint32_t entryId_ = 0;
  std::unordered_map<uint32_t, std::string> stringById_;
  std::unordered_map<uint32_t, uint32_t> fileIndexByString_;
  std::unordered_map<uint64_t, uint32_t> lineIndexByKey_;
  // Phi copies per CFG edge, keyed by (from label << 32 | to label), before placement.
  std::unordered_map<uint64_t, std::vector<PhiCopy>> pendingEdges_;
  std::vector<std::vector<uint32_t>> callees_;  // per function index
  std::vector<std::vector<bool>> homed_;        // per function index, per parameter
  // Per function being lowered: each pointer's root variable or parameter; the roots that are
  // the function's own (locals, homed parameters) and its callers' (pointer parameters).
  std::unordered_map<uint32_t, uint32_t> roots_;
  std::unordered_set<uint32_t> localRoots_, openParameterRoots_;
  std::unordered_set<uint32_t> loadsInPlace_;  // of the block being lowered
  uint32_t nextMemberSamplerBinding_ = ~0u;     // see addMemberSamplers; ~0u until first needed
  static constexpr uint32_t kMaxMemberSamplers = 4096;  // as many as reflection lists
};

std::string capabilityName(uint32_t capability);

}  // namespace pipette::interp
