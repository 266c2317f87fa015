// Loads that read a variable in place. Unoptimized SPIR-V loads a local into a fresh value
// before every use (`x + 1.0` is OpLoad x, then OpFAdd), and a load is a copy of every lane.
// When nothing can write the variable between the load and the value's last use, and every
// use is in the load's block, the value may simply name the variable's own words, as a load
// from read-only memory already does (lowerLoad, ops_memory.cpp): the load copies nothing.
// It stays in the instruction list as a no-op, so the debug hook still sees the read (the
// trace recorder reports reads of variables never written) and the budget counts it. What could
// write the variable: a store or copy through a pointer into the same variable, one into a
// pointer parameter that may point at a global, a call (for a global, or when the variable
// is an argument), and any other instruction taking a pointer into it (modf, frexp).
// Composite extracts and copies of the value are views of its words, so their uses count as
// the value's own.
#include <unordered_set>

#include "interpreter/decode_internal.hpp"
#include "interpreter/exec_state.hpp"

namespace pipette::interp {

namespace {

bool isPointerDerivation(spv::Op op) {
  return op == spv::OpAccessChain || op == spv::OpInBoundsAccessChain || op == spv::OpCopyObject;
}

void opReadInPlace(ExecState&, const Instruction&) {}

bool isView(spv::Op op) {
  return op == spv::OpCompositeExtract || op == spv::OpCopyObject || op == spv::OpCopyLogical;
}

}  // namespace

// The variable (or pointer parameter) every pointer of the function is derived from.
void ModuleDecoder::collectPointerRoots(const RawFunction& rf, uint32_t functionIndex) {
  roots_.clear();
  localRoots_.clear();
  openParameterRoots_.clear();
  for (uint32_t p = 0; p < rf.parameters.size(); ++p) {
    const uint32_t id = rf.parameters[p]->operand(2);
    roots_[id] = id;
    const bool homed = functionIndex < homed_.size() && p < homed_[functionIndex].size() && homed_[functionIndex][p];
    if (homed) localRoots_.insert(id);  // its home is a copy of the function's own
    else openParameterRoots_.insert(id);
  }
  for (const RawInstruction& ri : raw_)
    if (ri.op == spv::OpVariable && !roots_.count(ri.operand(2))) roots_[ri.operand(2)] = ri.operand(2);
  for (const RawBlock& b : rf.blocks)
    for (const RawInstruction* ri : b.instructions) {
      if (ri->op == spv::OpVariable) localRoots_.insert(ri->operand(2));
      if (!isPointerDerivation(ri->op)) continue;
      auto base = roots_.find(ri->operand(3));
      if (base != roots_.end()) roots_[ri->operand(2)] = base->second;
    }
}

// Whether writing through a pointer with root `written` (0: unknown) may change what a
// pointer with root `read` points at.
bool ModuleDecoder::mayWrite(uint32_t written, uint32_t read) const {
  if (written == 0 || written == read) return true;
  // A caller's pointer reaches no local of this function, but it may reach a global.
  return openParameterRoots_.count(written) && !localRoots_.count(read);
}

// Whether instruction `ri` may write what root `read` points at.
bool ModuleDecoder::mayWriteRoot(const RawInstruction& ri, uint32_t read) const {
  auto rootOf = [&](uint32_t id) {
    auto it = roots_.find(id);
    return it == roots_.end() ? 0u : it->second;
  };
  switch (ri.op) {
    case spv::OpLoad: case spv::OpAccessChain: case spv::OpInBoundsAccessChain: case spv::OpCopyObject:
    case spv::OpLine: case spv::OpNoLine: case spv::OpSelectionMerge: case spv::OpLoopMerge:
      return false;
    case spv::OpVariable:
      return ri.operand(2) == read;
    case spv::OpStore: case spv::OpCopyMemory:
      return mayWrite(rootOf(ri.operand(1)), read);
    case spv::OpFunctionCall:
      if (!localRoots_.count(read)) return true;  // the callee may write a global
      for (uint32_t i = 4; i < ri.wordCount; ++i)
        if (roots_.count(ri.w[i]) && rootOf(ri.w[i]) == read) return true;
      return false;
    default:
      for (uint32_t i = 1; i < ri.wordCount; ++i)
        if (roots_.count(ri.w[i]) && mayWrite(rootOf(ri.w[i]), read)) return true;
      return false;
  }
}

// Fills loadsInPlace_ with the loads of `block` that may read their variable in place. Each
// load's scan stops at the first possible write or once every use is seen, so a long block
// of loads used at once costs about its length.
void ModuleDecoder::chooseLoadsInPlace(const RawBlock& block) {
  loadsInPlace_.clear();
  const auto& code = block.instructions;
  auto usesOf = [&](uint32_t id) { return id < d_.uses.size() ? d_.uses[id] : 0u; };
  for (size_t i = 0; i < code.size(); ++i) {
    const RawInstruction& load = *code[i];
    if (load.op != spv::OpLoad) continue;
    auto root = roots_.find(load.operand(3));
    if (root == roots_.end()) continue;
    std::unordered_set<uint32_t> live{load.operand(2)};  // the value and its views
    uint64_t pending = usesOf(load.operand(2));           // their uses not seen yet
    for (size_t k = i + 1; k < code.size() && pending; ++k) {
      const RawInstruction& ri = *code[k];
      if (mayWriteRoot(ri, root->second)) break;
      bool uses = false;
      for (uint32_t w = 1; w < ri.wordCount; ++w)
        if (live.count(ri.w[w])) --pending, uses = true;
      if (uses && isView(ri.op) && live.insert(ri.operand(2)).second) pending += usesOf(ri.operand(2));
    }
    if (!pending) loadsInPlace_.insert(load.operand(2));
  }
}

// The load `ri` as a name for its variable's words, if it was chosen and nothing claimed a
// register for its value first (a phi on a back edge may have).
bool ModuleDecoder::lowerLoadInPlace(const RawInstruction& ri) {
  if (!loadsInPlace_.count(ri.operand(2))) return false;
  Module& m = d_.module();
  const auto p = d_.staticPointer(ri.operand(3));
  if (!p || m.regOf[ri.operand(2)] != kNoReg) return false;
  // Read-only memory is lowerLoad's, which emits nothing at all for it.
  const auto storage = static_cast<spv::StorageClass>(d_.type(d_.typeOf(ri.operand(3))).storageClass);
  if (storage != spv::StorageClassFunction && storage != spv::StorageClassPrivate) return false;
  m.typeOfId[ri.operand(2)] = ri.operand(1);
  m.regOf[ri.operand(2)] = *p;
  Instruction& in = d_.emit(ri, opReadInPlace, *p);
  in.a = *p;  // what the debug side table reads as the load's source
  in.n = d_.type(ri.operand(1)).words;
  return true;
}

}  // namespace pipette::interp
