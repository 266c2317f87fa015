// The debug side table (interpreter/debug/debug_info.hpp), built at the end of decoding while
// the raw instructions, the static pointers of variables and the member names are at hand:
// variables with their GLSL types, registers, declaring lines and scopes; each instruction's
// origin, operands and memory access; the line table.
#define SPV_ENABLE_UTILITY_CODE
#include <algorithm>
#include <spirv/unified1/GLSL.std.450.h>

#include "interpreter/debug/debug_info.hpp"
#include "interpreter/decode_internal.hpp"

namespace pipette::interp {

namespace {

using debug::DebugInfo;
using debug::MemoryAccess;
using debug::Variable;
using debug::VariableRole;

VariableRole roleOf(uint32_t storageClass, const debug::GlslType& type) {
  switch (static_cast<spv::StorageClass>(storageClass)) {
    case spv::StorageClassInput: return VariableRole::Input;
    case spv::StorageClassOutput: return VariableRole::Output;
    case spv::StorageClassPrivate: return VariableRole::Global;
    case spv::StorageClassFunction: return VariableRole::Local;
    case spv::StorageClassUniformConstant:
      return type.kind == debug::GlslType::Kind::Struct ? VariableRole::Uniform : VariableRole::Sampler;
    default: return VariableRole::Uniform;
  }
}

// The ids an instruction reads as values (not literals, not the function or set it names).
std::vector<uint32_t> valueOperands(const RawInstruction& ri, const Module& m) {
  bool hasResult = false, hasType = false;
  spv::HasResultAndType(ri.op, &hasResult, &hasType);
  uint32_t first = 1 + (hasType ? 1 : 0) + (hasResult ? 1 : 0), last = ri.wordCount;
  switch (ri.op) {
    case spv::OpExtInst: first = 5; break;
    case spv::OpCompositeExtract: case spv::OpLoad: last = std::min<uint32_t>(last, 4); break;
    case spv::OpCompositeInsert: case spv::OpVectorShuffle: last = std::min<uint32_t>(last, 5); break;
    case spv::OpStore: last = std::min<uint32_t>(last, 3); break;
    case spv::OpSwitch: case spv::OpBranchConditional: case spv::OpReturnValue: last = std::min<uint32_t>(last, 2); break;
    case spv::OpFunctionCall: first = 4; break;
    case spv::OpBranch: case spv::OpSelectionMerge: case spv::OpLoopMerge: last = first; break;
    default: break;
  }
  std::vector<uint32_t> ids;
  for (uint32_t i = first; i < last; ++i) {
    const uint32_t w = ri.w[i];
    if (ri.op == spv::OpPhi && (i - first) % 2 == 1) continue;  // the parent labels
    if (w < m.typeOfId.size() && m.typeOfId[w] != 0) ids.push_back(w);
  }
  return ids;
}

class DebugInfoBuilder {
 public:
  DebugInfoBuilder(const Module& m, const Decoder& d) : m_(m), d_(d), info_(std::make_shared<DebugInfo>()) {}

  std::shared_ptr<DebugInfo> build() {
    info_->functions.resize(m_.functions.size());
    info_->memberNames = d_.memberNames;
    size_t firstFunction = 0;
    while (firstFunction < d_.raw.size() && d_.raw[firstFunction].op != spv::OpFunction) ++firstFunction;
    for (size_t i = 0; i < firstFunction; ++i)
      if (d_.raw[i].op == spv::OpVariable) addGlobal(d_.raw[i]);
    walkFunctions(firstFunction);
    addRanges();
    addInstructions();
    addLineTable();
    return info_;
  }

 private:
  debug::GlslType typeOf(uint32_t typeId) const { return debug::glslTypeOf(m_, typeId, d_.memberNames); }

  uint32_t addVariable(Variable v) {
    info_->variables.push_back(std::move(v));
    const uint32_t index = static_cast<uint32_t>(info_->variables.size() - 1);
    info_->variableOfId.emplace(info_->variables.back().id, index);
    return index;
  }

  // A global variable; the members of an unnamed block (glslang's gl_DefaultUniformBlock of
  // loose uniforms, gl_PerVertex) are variables of their own, as the student wrote them.
  void addGlobal(const RawInstruction& ri) {
    const uint32_t id = ri.operand(2), storage = ri.operand(3);
    const uint32_t pointee = m_.types[ri.operand(1)].element;
    auto reg = d_.staticPointer(id);
    if (!reg) return;
    Variable v;
    v.id = id;
    v.name = m_.names[id];
    v.type = typeOf(pointee);
    v.storageClass = storage;
    v.role = roleOf(storage, v.type);
    v.reg = *reg;
    v.initialized = v.role != VariableRole::Output && (v.role != VariableRole::Global || ri.wordCount > 4);
    if (!v.name.empty() || v.type.kind != debug::GlslType::Kind::Struct) {
      addVariable(std::move(v));
      return;
    }
    for (uint32_t i = 0; i < v.type.members.size(); ++i) {
      Variable member = v;
      member.name = v.type.memberNames[i];
      member.type = v.type.members[i];
      member.role = roleOf(storage, member.type);
      member.reg = v.reg + v.type.memberOffsets[i] * uint32_t(kLanes);
      addVariable(std::move(member));
    }
  }

  void addParameter(const RawInstruction& ri, uint32_t function) {
    const uint32_t typeId = ri.operand(1), id = ri.operand(2);
    Variable v;
    v.id = id;
    v.name = m_.names[id];
    v.type = typeOf(typeId);
    v.role = VariableRole::Parameter;
    v.function = static_cast<int32_t>(function);
    const uint32_t index = uint32_t(info_->functions[function].parameters.size());
    const ParameterPassing passing = m_.functions[function].parameterPassing[index];
    const bool pointer = passing == ParameterPassing::Pointer;
    v.storageClass = pointer ? m_.types[typeId].storageClass : uint32_t(spv::StorageClassFunction);
    v.home = pointer ? Variable::Home::PointerParameter : Variable::Home::Register;
    // A homed parameter is a copy of what its argument points at, in the callee's register.
    v.reg = passing == ParameterPassing::Home ? m_.functions[function].parameterRegs[index] : m_.regOf[id];
    v.initialized = true;
    v.declarationLine = info_->functions[function].declarationLine;
    info_->functions[function].parameters.push_back(addVariable(std::move(v)));
  }

  void addLocal(const RawInstruction& ri, uint32_t function) {
    auto reg = d_.staticPointer(ri.operand(2));
    if (!reg) return;
    Variable v;
    v.id = ri.operand(2);
    v.name = m_.names[v.id];
    v.type = typeOf(m_.types[ri.operand(1)].element);
    v.role = VariableRole::Local;
    v.storageClass = spv::StorageClassFunction;
    v.function = static_cast<int32_t>(function);
    v.reg = *reg;
    v.temporary = v.name.empty();
    info_->functions[function].locals.push_back(addVariable(std::move(v)));
  }

  // First reference (raw order) and every block that refers to each local, per function.
  struct References {
    uint32_t firstLine = 0;
    bool firstIsStore = false;
    uint32_t firstBlock = ~0u;
    std::vector<uint32_t> blocks;
    bool passedToCall = false;
  };

  void walkFunctions(size_t firstFunction);
  void noteReferences(const RawInstruction& ri, uint32_t block,
                      std::unordered_map<uint32_t, uint32_t>& baseOf,
                      std::unordered_map<uint32_t, References>& refs);
  void finishLocals(uint32_t function, std::unordered_map<uint32_t, References>& refs);
  void scopeOf(Variable& v, uint32_t function, const References& r) const;
  void addRanges();
  void addInstructions();
  MemoryAccess accessOf(const RawInstruction& ri, const Instruction& in, bool secondOfPair, bool write) const;
  void addLineTable();

  const Module& m_;
  const Decoder& d_;
  std::shared_ptr<DebugInfo> info_;
  std::unordered_map<uint32_t, uint32_t> globalFirstLine_;  // variable id -> first referencing line
};

void DebugInfoBuilder::walkFunctions(size_t firstFunction) {
  int32_t function = -1;
  uint32_t block = ~0u;
  std::unordered_map<uint32_t, uint32_t> blockOfLabel, baseOf;
  std::unordered_map<uint32_t, References> refs;
  for (size_t i = firstFunction; i < d_.raw.size(); ++i) {
    const RawInstruction& ri = d_.raw[i];
    if (ri.op == spv::OpFunction) {
      auto it = d_.functionIndexById.find(ri.operand(2));
      function = it == d_.functionIndexById.end() ? -1 : int32_t(it->second);
      if (function < 0) continue;
      const Function& f = m_.functions[function];
      debug::FunctionInfo& fi = info_->functions[function];
      fi.name = f.name.substr(0, f.name.find('('));
      fi.declarationLine = ri.sourceLine;
      fi.returnType = typeOf(ri.operand(1));
      blockOfLabel.clear();
      for (uint32_t b = 0; b < f.blockCount; ++b) blockOfLabel[m_.blocks[f.firstBlock + b].labelId] = b;
      refs.clear();
      continue;
    }
    if (function < 0) continue;
    if (ri.op == spv::OpFunctionEnd) {
      finishLocals(uint32_t(function), refs);
      function = -1;
    } else if (ri.op == spv::OpFunctionParameter) {
      addParameter(ri, uint32_t(function));
    } else if (ri.op == spv::OpLabel) {
      auto it = blockOfLabel.find(ri.operand(1));
      block = it == blockOfLabel.end() ? ~0u : it->second;
    } else if (ri.op == spv::OpVariable) {
      addLocal(ri, uint32_t(function));
      if (ri.wordCount > 4) noteReferences(ri, block, baseOf, refs);
    } else {
      noteReferences(ri, block, baseOf, refs);
    }
  }
}

void DebugInfoBuilder::noteReferences(const RawInstruction& ri, uint32_t block,
                                      std::unordered_map<uint32_t, uint32_t>& baseOf,
                                      std::unordered_map<uint32_t, References>& refs) {
  if (block == ~0u) return;  // an unreachable block
  bool hasResult = false, hasType = false;
  spv::HasResultAndType(ri.op, &hasResult, &hasType);
  const uint32_t first = 1 + (hasType ? 1 : 0) + (hasResult ? 1 : 0);
  // A pointer derived from a variable refers to it.
  if ((ri.op == spv::OpAccessChain || ri.op == spv::OpInBoundsAccessChain || ri.op == spv::OpCopyObject) &&
      ri.wordCount > 3) {
    auto base = baseOf.find(ri.operand(3));
    baseOf[ri.operand(2)] = base != baseOf.end() ? base->second : ri.operand(3);
  }
  for (uint32_t i = ri.op == spv::OpVariable ? 2 : first; i < ri.wordCount; ++i) {
    auto base = baseOf.find(ri.w[i]);
    const uint32_t id = base != baseOf.end() ? base->second : ri.w[i];
    auto v = info_->variableOfId.find(id);
    if (v == info_->variableOfId.end()) continue;
    if (info_->variables[v->second].function < 0) {
      globalFirstLine_.emplace(id, ri.sourceLine);
      continue;
    }
    References& r = refs[id];
    if (r.blocks.empty()) {
      r.firstLine = ri.sourceLine;
      r.firstIsStore = ri.op == spv::OpStore || ri.op == spv::OpVariable;
      r.firstBlock = block;
    }
    r.blocks.push_back(block);
    if (ri.op == spv::OpFunctionCall && i >= 4) r.passedToCall = true;
  }
}

void DebugInfoBuilder::finishLocals(uint32_t function, std::unordered_map<uint32_t, References>& refs) {
  for (uint32_t index : info_->functions[function].locals) {
    Variable& v = info_->variables[index];
    const References& r = refs[v.id];
    v.declarationLine = r.firstLine;
    // glslang copies every argument into a local named "param" that it passes to the call.
    if (v.name == "param" && r.passedToCall) v.temporary = true;
    scopeOf(v, function, r);
  }
}

// The innermost structured construct holding every block that refers to `v`: a selection's
// blocks lie strictly between its header and its merge block in structured order, a loop's
// from its header up to its merge block. A variable first stored in the block that enters a
// loop and referred to only inside the loop otherwise (a `for` init variable) is the loop's.
void DebugInfoBuilder::scopeOf(Variable& v, uint32_t function, const References& r) const {
  const Function& f = m_.functions[function];
  v.scopeBegin = 0;
  v.scopeEnd = f.blockCount;
  if (r.blocks.empty()) return;
  auto blockAt = [&](uint32_t b) -> const Block& { return m_.blocks[f.firstBlock + b]; };
  std::vector<uint32_t> blocks = r.blocks;
  if (r.firstIsStore) {
    const Block& entry = blockAt(r.firstBlock);
    const Instruction& t = m_.instructions[entry.firstInstruction + entry.instructionCount - 1];
    const uint32_t target = t.opcode == spv::OpBranch ? m_.extra[t.extra] : ~0u;
    if (target < f.blockCount && blockAt(target).continueBlock != ~0u) {
      const uint32_t merge = blockAt(target).mergeBlock;
      std::vector<uint32_t> rest(blocks.begin() + 1, blocks.end());
      if (std::all_of(rest.begin(), rest.end(), [&](uint32_t b) { return b >= target && b < merge; }))
        blocks = rest.empty() ? std::vector<uint32_t>{target} : rest;
    }
  }
  for (uint32_t h = 0; h < f.blockCount; ++h) {
    const Block& header = blockAt(h);
    if (header.mergeBlock == ~0u || header.mergeBlock > f.blockCount) continue;
    const uint32_t begin = header.continueBlock != ~0u ? h : h + 1, end = header.mergeBlock;
    if (end - begin >= v.scopeEnd - v.scopeBegin) continue;
    if (std::all_of(blocks.begin(), blocks.end(), [&](uint32_t b) { return b >= begin && b < end; })) {
      v.scopeBegin = begin;
      v.scopeEnd = end;
    }
  }
}

void DebugInfoBuilder::addRanges() {
  for (uint32_t i = 0; i < info_->variables.size(); ++i) {
    Variable& v = info_->variables[i];
    if (v.function < 0) {
      auto line = globalFirstLine_.find(v.id);
      if (line != globalFirstLine_.end()) v.declarationLine = line->second;
    }
    if (v.home == Variable::Home::Register && v.type.words)
      info_->ranges.push_back({v.reg, v.reg + v.type.words * uint32_t(kLanes), i});
  }
  std::sort(info_->ranges.begin(), info_->ranges.end(),
            [](const DebugInfo::Range& a, const DebugInfo::Range& b) { return a.begin < b.begin; });
}

// What an emitted instruction reads or writes in variables' memory. OpCopyMemory is emitted
// as a load into a scratch register then a store (secondOfPair).
MemoryAccess DebugInfoBuilder::accessOf(const RawInstruction& ri, const Instruction& in,
                                        bool secondOfPair, bool write) const {
  auto access = [&](uint32_t pointerId, uint32_t reg) {
    return MemoryAccess{d_.staticPointer(pointerId) ? MemoryAccess::Kind::Static : MemoryAccess::Kind::Dynamic,
                        reg, in.n};
  };
  const bool copyStore = ri.op == spv::OpCopyMemory && secondOfPair;
  if (write) {
    if (ri.op == spv::OpStore || copyStore) return access(ri.operand(1), in.result);
    if (ri.op == spv::OpVariable) return access(ri.operand(2), in.result);
    if (ri.op == spv::OpCompositeConstruct && info_->variableAt(in.result))  // a forwarded store
      return {MemoryAccess::Kind::Static, in.result, in.n};
    if (ri.op == spv::OpExtInst && (ri.operand(4) == GLSLstd450Modf || ri.operand(4) == GLSLstd450Frexp))
      return {MemoryAccess::Kind::Static, in.b, in.n};
    return {};
  }
  if (ri.op == spv::OpLoad) return access(ri.operand(3), in.a);
  if (ri.op == spv::OpCopyMemory && !secondOfPair) return access(ri.operand(2), in.a);
  return {};
}

void DebugInfoBuilder::addInstructions() {
  uint32_t previousRaw = ~0u;
  for (size_t k = 0; k < m_.instructions.size(); ++k) {
    const Decoder::Origin& o = d_.origins[k];
    debug::InstructionInfo info;
    info.function = o.function;
    info.block = o.block;
    if (o.raw != ~0u) {
      const RawInstruction& ri = d_.raw[o.raw];
      const Instruction& in = m_.instructions[k];
      info.opcode = static_cast<uint16_t>(ri.op);
      if (ri.op == spv::OpExtInst) info.extInstruction = static_cast<uint16_t>(ri.operand(4));
      std::vector<uint32_t> ids = valueOperands(ri, m_);
      info.firstOperand = static_cast<uint32_t>(info_->operands.size());
      info.operandCount = static_cast<uint32_t>(ids.size());
      info_->operands.insert(info_->operands.end(), ids.begin(), ids.end());
      const bool second = o.raw == previousRaw;
      info.read = accessOf(ri, in, second, false);
      info.write = accessOf(ri, in, second, true);
      if (ri.op == spv::OpLoad && info.read.kind == MemoryAccess::Kind::Static) {
        uint32_t word = 0;
        if (const Variable* v = info_->variableAt(in.a, &word))
          info_->loadedFrom[ri.operand(2)] = {uint32_t(info_->indexOf(v)), word, in.n};
      }
    }
    previousRaw = o.raw;
    info_->instructions.push_back(info);
  }
  // Loads that cost nothing (read-only memory through a constant pointer) are not emitted.
  for (const RawInstruction& ri : d_.raw) {
    if (ri.op != spv::OpLoad || info_->loadedFrom.count(ri.operand(2))) continue;
    auto p = d_.staticPointer(ri.operand(3));
    uint32_t word = 0;
    if (const Variable* v = p ? info_->variableAt(*p, &word) : nullptr)
      info_->loadedFrom[ri.operand(2)] = {uint32_t(info_->indexOf(v)), word, m_.types[ri.operand(1)].words};
  }
}

void DebugInfoBuilder::addLineTable() {
  for (uint32_t k = 0; k < m_.instructions.size(); ++k) {
    const uint32_t line = m_.instructions[k].sourceLine;
    if (line == 0 || line >= m_.lines.size()) continue;
    info_->lineTable.push_back({m_.lines[line].fileIndex, m_.lines[line].line, k});
  }
  std::sort(info_->lineTable.begin(), info_->lineTable.end(),
            [](const DebugInfo::LineEntry& a, const DebugInfo::LineEntry& b) {
              return std::tie(a.file, a.line, a.instruction) < std::tie(b.file, b.line, b.instruction);
            });
}

}  // namespace

void ModuleDecoder::buildDebugInfo() {
  module_->debugInfo = DebugInfoBuilder(*module_, d_).build();
}

}  // namespace pipette::interp
