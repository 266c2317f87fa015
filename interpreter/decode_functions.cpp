// Function bodies: blocks are put in structured order (every construct's blocks before its
// continue target, the continue target before the merge block), which is what lets the
// executor reconverge lanes by always running the lowest-numbered block any lane waits at.
// Phis become copies on the CFG edges that feed them.
#include <algorithm>
#include <unordered_set>
#include <functional>

#include "interpreter/decode_internal.hpp"
#include "interpreter/executor.hpp"

namespace pipette::interp {

namespace {

bool isTerminator(spv::Op op) {
  switch (op) {
    case spv::OpBranch: case spv::OpBranchConditional: case spv::OpSwitch: case spv::OpReturn:
    case spv::OpReturnValue: case spv::OpKill: case spv::OpUnreachable:
    case spv::OpTerminateInvocation:
      return true;
    default:
      return false;
  }
}

}  // namespace

std::vector<ModuleDecoder::RawFunction> ModuleDecoder::splitFunctions(
    std::span<const RawInstruction> body) {
  std::vector<RawFunction> functions;
  RawFunction* fn = nullptr;
  RawBlock* block = nullptr;
  for (const RawInstruction& ri : body) {
    switch (ri.op) {
      case spv::OpFunction:
        functions.emplace_back();
        fn = &functions.back();
        fn->id = ri.operand(2);
        fn->resultType = ri.operand(1);
        block = nullptr;
        continue;
      case spv::OpFunctionParameter:
        if (fn) fn->parameters.push_back(&ri);
        continue;
      case spv::OpFunctionEnd:
        fn = nullptr;
        block = nullptr;
        continue;
      case spv::OpLabel:
        if (!fn) break;
        fn->blocks.emplace_back();
        block = &fn->blocks.back();
        block->label = ri.operand(1);
        continue;
      default:
        break;
    }
    if (!block) {
      if (ri.op != spv::OpLine && ri.op != spv::OpNoLine && ri.op != spv::OpExtInst)
        d_.refuse(ri, std::string("malformed SPIR-V: ") + opcodeName(ri.op) + " outside a block");
      continue;
    }
    block->instructions.push_back(&ri);
    if (ri.op == spv::OpLoopMerge) {
      block->mergeLabel = ri.operand(1);
      block->continueLabel = ri.operand(2);
    } else if (ri.op == spv::OpSelectionMerge) {
      block->mergeLabel = ri.operand(1);
    } else if (ri.op == spv::OpBranch) {
      block->successors = {ri.operand(1)};
    } else if (ri.op == spv::OpBranchConditional) {
      block->successors = {ri.operand(2), ri.operand(3)};
    } else if (ri.op == spv::OpSwitch) {
      block->successors.push_back(ri.operand(2));
      for (uint32_t i = 4; i < ri.wordCount; i += 2) block->successors.push_back(ri.w[i]);
    }
    if (isTerminator(ri.op)) block = nullptr;
  }
  return functions;
}

// Reverse post-order of a depth-first walk that visits a header's merge block first and its
// continue target second: both then finish before the construct's body, so in reverse
// post-order they come after every block of the construct.
std::vector<uint32_t> ModuleDecoder::structuredOrder(const RawFunction& rf) {
  std::unordered_map<uint32_t, uint32_t> indexOf;
  for (uint32_t i = 0; i < rf.blocks.size(); ++i) indexOf[rf.blocks[i].label] = i;
  std::vector<uint8_t> state(rf.blocks.size(), 0);
  std::vector<uint32_t> postOrder;
  // Iterative DFS (a student's shader can nest deeply; no recursion on the native stack).
  struct Frame { uint32_t block; std::vector<uint32_t> next; size_t at; };
  std::vector<Frame> stack;
  auto push = [&](uint32_t b) {
    state[b] = 1;
    const RawBlock& rb = rf.blocks[b];
    Frame f{b, {}, 0};
    if (rb.mergeLabel && indexOf.count(rb.mergeLabel)) f.next.push_back(indexOf[rb.mergeLabel]);
    if (rb.continueLabel && indexOf.count(rb.continueLabel))
      f.next.push_back(indexOf[rb.continueLabel]);
    for (auto it = rb.successors.rbegin(); it != rb.successors.rend(); ++it)
      if (indexOf.count(*it)) f.next.push_back(indexOf[*it]);
    stack.push_back(std::move(f));
  };
  if (!rf.blocks.empty()) push(0);
  while (!stack.empty()) {
    Frame& f = stack.back();
    if (f.at < f.next.size()) {
      uint32_t n = f.next[f.at++];
      if (state[n] == 0) push(n);
      continue;
    }
    postOrder.push_back(f.block);
    stack.pop_back();
  }
  std::reverse(postOrder.begin(), postOrder.end());
  return postOrder;  // unreachable blocks are dropped: no lane can ever reach them
}

void ModuleDecoder::declareFunction(const RawFunction& rf) {
  Module& m = d_.module();
  Function f;
  f.id = rf.id;
  f.name = m.names[rf.id];
  const uint32_t index = static_cast<uint32_t>(m.functions.size());
  for (uint32_t i = 0; i < rf.parameters.size(); ++i) {
    const RawInstruction* p = rf.parameters[i];
    uint32_t typeId = p->operand(1), id = p->operand(2);
    const bool pointer = m.types[typeId].kind == TypeKind::Pointer;
    if (pointer && homed_[index][i]) {
      // The parameter names a variable of the callee's own: loads and access chains through
      // it are resolved while decoding, like those of any local.
      const uint32_t words = m.types[m.types[typeId].element].words;
      const uint32_t home = d_.allocate(words);
      m.typeOfId[id] = typeId;
      d_.setStaticPointer(id, home);
      f.parameterRegs.push_back(home);
      f.parameterPassing.push_back(ParameterPassing::Home);
      f.parameterWords.push_back(words);
      continue;
    }
    f.parameterRegs.push_back(d_.defineResult(typeId, id));
    f.parameterPassing.push_back(pointer ? ParameterPassing::Pointer : ParameterPassing::Value);
    f.parameterWords.push_back(pointer ? 1 : m.types[typeId].words);
  }
  const Type& rt = m.types[rf.resultType];
  if (rt.kind != TypeKind::Void) {
    f.returnWords = rt.words;
    f.returnReg = d_.allocate(rt.words);
  }
  d_.functionIndexById[rf.id] = static_cast<uint32_t>(m.functions.size());
  m.functions.push_back(std::move(f));
}

void ModuleDecoder::decodeFunctions(std::span<const RawInstruction> body) {
  std::vector<RawFunction> functions = splitFunctions(body);
  if (d_.failed()) return;
  chooseParameterHomes(functions);
  for (const RawFunction& rf : functions) declareFunction(rf);
  callees_.assign(functions.size(), {});
  for (uint32_t i = 0; i < functions.size() && !d_.failed(); ++i) {
    collectPhis(functions[i]);
    lowerFunction(functions[i], i);
  }
  if (!d_.failed()) checkRecursion();
  if (!d_.failed())
    for (const RawFunction& rf : functions)
      if (rf.id == entryId_) skipResetsOfStoredVariables(rf);
}

// Outputs and locals are reset before every run (Module::perRunInit) so that nothing leaks
// from one batch into the next. A variable that the entry block stores whole before anything
// else touches it, and before any call (a callee could read a global), is overwritten for
// every lane that runs anyway: its reset is dropped. vec4 fragColor = ...; as the first
// thing a shader does is the common case.
void ModuleDecoder::skipResetsOfStoredVariables(const RawFunction& entry) {
  if (entry.blocks.empty()) return;
  Module& m = d_.module();
  std::unordered_set<uint32_t> touched;
  for (const RawInstruction* ri : entry.blocks[0].instructions) {
    if (ri->op == spv::OpFunctionCall || isTerminator(ri->op)) break;
    if (ri->op == spv::OpStore && !touched.count(ri->operand(1))) {
      const uint32_t var = ri->operand(1);
      if (auto p = d_.staticPointer(var)) {
        const uint32_t words = d_.type(d_.pointeeType(var)).words;
        std::erase_if(m.perRunInit, [&](const Module::Init& init) {
          return init.reg == *p && init.words.size() == words;
        });
      }
    }
    // Every word counts as an id it touches (a literal equal to a variable's id only makes
    // this more careful); a function variable's declaration defines it without touching it.
    if (ri->op == spv::OpVariable && ri->wordCount <= 4) continue;
    for (uint32_t i = 1; i < ri->wordCount; ++i) touched.insert(ri->w[i]);
  }
}

void ModuleDecoder::collectPhis(const RawFunction& rf) {
  for (const RawBlock& b : rf.blocks)
    for (const RawInstruction* ri : b.instructions) {
      if (ri->op != spv::OpPhi) continue;
      uint32_t typeId = ri->operand(1), id = ri->operand(2);
      if (d_.type(typeId).kind == TypeKind::Pointer) {
        d_.refuse(*ri, "OpPhi of pointers (VariablePointers) is not implemented");
        return;
      }
      uint32_t dst = d_.defineResult(typeId, id);
      for (uint32_t i = 3; i + 1 < ri->wordCount; i += 2) {
        uint64_t key = (uint64_t(ri->w[i + 1]) << 32) | b.label;
        pendingEdges_[key].push_back({dst, d_.reg(ri->w[i]), d_.type(typeId).words});
      }
    }
}

// Places the phi copies of one edge in Module::phiCopies; returns their start (the count is
// stored by the caller). Phis read their inputs simultaneously: when one phi's input is
// another phi of the same block, all inputs go through temporaries first.
uint32_t ModuleDecoder::edgeCopies(uint32_t fromLabel, uint32_t toLabel) {
  Module& m = d_.module();
  uint32_t start = static_cast<uint32_t>(m.phiCopies.size());
  auto it = pendingEdges_.find((uint64_t(fromLabel) << 32) | toLabel);
  if (it == pendingEdges_.end()) return start;
  const std::vector<PhiCopy>& copies = it->second;
  bool conflict = false;
  // Sources may be views into other registers (ops_composite.cpp), so compare ranges.
  for (const PhiCopy& a : copies)
    for (const PhiCopy& b : copies)
      if (a.src < b.dst + b.words * kLanes && b.dst < a.src + a.words * kLanes) conflict = true;
  if (!conflict) {
    m.phiCopies.insert(m.phiCopies.end(), copies.begin(), copies.end());
    return start;
  }
  std::vector<PhiCopy> second;
  for (const PhiCopy& c : copies) {
    uint32_t temp = d_.allocate(c.words);
    m.phiCopies.push_back({temp, c.src, c.words});
    second.push_back({c.dst, temp, c.words});
  }
  m.phiCopies.insert(m.phiCopies.end(), second.begin(), second.end());
  return start;
}

void ModuleDecoder::lowerFunction(const RawFunction& rf, uint32_t functionIndex) {
  Module& m = d_.module();
  std::vector<uint32_t> order = structuredOrder(rf);
  d_.currentFunction = functionIndex;
  const auto returns = std::count_if(rf.blocks.begin(), rf.blocks.end(), [](const RawBlock& b) {
    return !b.instructions.empty() &&
           (b.instructions.back()->op == spv::OpReturn || b.instructions.back()->op == spv::OpReturnValue);
  });
  d_.forwardStores = rf.id == entryId_ && returns <= 1;
  d_.blockIndexByLabel.clear();
  for (uint32_t i = 0; i < order.size(); ++i) d_.blockIndexByLabel[rf.blocks[order[i]].label] = i;
  collectPointerRoots(rf, functionIndex);
  Function& f = m.functions[functionIndex];
  f.firstBlock = static_cast<uint32_t>(m.blocks.size());
  f.blockCount = static_cast<uint32_t>(order.size());
  for (uint32_t b : order) {
    const RawBlock& rb = rf.blocks[b];
    d_.currentBlock = static_cast<uint32_t>(m.blocks.size()) - f.firstBlock;
    Block block;
    block.labelId = rb.label;
    block.firstInstruction = static_cast<uint32_t>(m.instructions.size());
    if (rb.mergeLabel) block.mergeBlock = d_.blockIndexByLabel.count(rb.mergeLabel)
                                              ? d_.blockIndexByLabel[rb.mergeLabel] : ~0u;
    if (rb.continueLabel) block.continueBlock = d_.blockIndexByLabel.count(rb.continueLabel)
                                                    ? d_.blockIndexByLabel[rb.continueLabel] : ~0u;
    if (rb.instructions.empty() || !isTerminator(rb.instructions.back()->op)) {
      d_.refuse(rb.instructions.empty() ? RawInstruction{} : *rb.instructions.back(),
                "malformed SPIR-V: a block without a terminator");
      return;
    }
    d_.blockStart = block.firstInstruction;
    chooseLoadsInPlace(rb);
    for (const RawInstruction* ri : rb.instructions) {
      if (isTerminator(ri->op)) lowerTerminator(rb, *ri);
      else lowerInstruction(*ri);
      if (d_.failed()) return;
    }
    block.instructionCount = static_cast<uint32_t>(m.instructions.size()) - block.firstInstruction;
    m.blocks.push_back(block);
  }
}

void ModuleDecoder::lowerInstruction(const RawInstruction& ri) {
  switch (ri.op) {
    case spv::OpPhi: case spv::OpLoopMerge: case spv::OpSelectionMerge: case spv::OpLine:
    case spv::OpNoLine: case spv::OpNop:
      return;
    case spv::OpUndef: {
      uint32_t reg = d_.defineResult(ri.operand(1), ri.operand(2));
      d_.module().initialValues.push_back({reg, std::vector<uint32_t>(d_.type(ri.operand(1)).words, 0)});
      return;
    }
    case spv::OpLoad:
      if (lowerLoadInPlace(ri)) return;
      break;
    case spv::OpFunctionCall: {
      auto it = d_.functionIndexById.find(ri.operand(3));
      if (it == d_.functionIndexById.end()) {
        d_.refuse(ri, "call of an undefined function");
        return;
      }
      callees_[d_.currentFunction].push_back(it->second);
      lowerFunctionCall(d_, ri, it->second);
      return;
    }
    default:
      break;
  }
  if (lowerArithmetic(d_, ri) || lowerLogic(d_, ri) || lowerConversion(d_, ri) ||
      lowerComposite(d_, ri) || lowerMemory(d_, ri) || lowerDerivative(d_, ri) ||
      lowerImage(d_, ri) || lowerGlslStd450(d_, ri) || lowerMiscellaneous(d_, ri))
    return;
  if (!d_.failed())
    d_.refuse(ri, std::string(opcodeName(ri.op)) + " is not implemented by Pipette's interpreter");
}

void ModuleDecoder::lowerTerminator(const RawBlock& block, const RawInstruction& ri) {
  auto target = [&](uint32_t label) {
    auto it = d_.blockIndexByLabel.find(label);
    return it == d_.blockIndexByLabel.end() ? ~0u : it->second;
  };
  auto edge = [&](uint32_t label, std::vector<uint32_t>& out) {
    uint32_t start = edgeCopies(block.label, label);
    out.push_back(target(label));
    out.push_back(start);
    out.push_back(static_cast<uint32_t>(d_.module().phiCopies.size()) - start);
  };
  Instruction& in = d_.emit(ri, nullptr);
  std::vector<uint32_t> edges;
  switch (ri.op) {
    case spv::OpBranch:
      edge(ri.operand(1), edges);
      break;
    case spv::OpBranchConditional:
      in.a = d_.reg(ri.operand(1));
      edge(ri.operand(2), edges);
      edge(ri.operand(3), edges);
      break;
    case spv::OpSwitch: {
      in.a = d_.reg(ri.operand(1));
      if (d_.wordsOf(ri.operand(1)) != 1) {
        d_.refuse(ri, "OpSwitch on a non-32-bit selector is not implemented");
        return;
      }
      edge(ri.operand(2), edges);
      for (uint32_t i = 3; i + 1 < ri.wordCount; i += 2) {
        edges.push_back(ri.w[i]);
        edge(ri.w[i + 1], edges);
      }
      in.n = (ri.wordCount - 3) / 2;
      break;
    }
    case spv::OpReturnValue:
      in.a = d_.reg(ri.operand(1));
      in.n = d_.wordsOf(ri.operand(1));
      break;
    case spv::OpKill: case spv::OpTerminateInvocation:
      d_.module().usesDiscard = true;
      break;
    default:
      break;
  }
  if (!edges.empty()) {
    in.extra = d_.addExtra(edges);
    in.extraCount = static_cast<uint32_t>(edges.size());
  }
}

void ModuleDecoder::checkRecursion() {
  // Depth-first search for a cycle in the call graph (GLSL forbids recursion; glslang
  // reports it, but a hand-written module must not make the executor loop forever).
  std::vector<uint8_t> state(callees_.size(), 0);
  std::function<bool(uint32_t)> visit = [&](uint32_t f) {
    state[f] = 1;
    for (uint32_t c : callees_[f]) {
      if (state[c] == 1) return true;
      if (state[c] == 0 && visit(c)) return true;
    }
    state[f] = 2;
    return false;
  };
  for (uint32_t f = 0; f < callees_.size(); ++f)
    if (state[f] == 0 && visit(f)) {
      d_.refuse(RawInstruction{}, "function '" + d_.module().functions[f].name +
                                      "' is recursive; GLSL does not allow recursion");
      return;
    }
}

}  // namespace pipette::interp
