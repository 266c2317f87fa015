// Variables, loads, stores and access chains. Every variable has a fixed place in the
// register file (GLSL has no recursion), so a pointer whose indices are all constants is
// resolved while decoding and its loads and stores are plain copies. A pointer with a
// dynamic index, or a pointer parameter, is a register holding one word address per lane;
// indices are clamped to the array so no lane can reach outside its variable.
#include <algorithm>

#include "interpreter/lane_ops.hpp"

namespace pipette::interp {

namespace {

// Stores honour the active mask: helper lanes still store (their values feed derivatives),
// lanes waiting at other blocks do not.
void opStoreStatic(ExecState& s, const Instruction& in) {
  copyMasked(s, in.result, in.a, in.n, s.active);
}

// Through a pointer register. Where every active lane points at the same place (a pointer
// parameter, a uniform index) the value is one contiguous copy; else a gather, lane by lane.
void opLoadDynamic(ExecState& s, const Instruction& in) {
  const uint32_t* pointer = s.creg<uint32_t>(in.a);
  if (const uint32_t at = uniformWord(s, pointer); at != kNotUniform) return copyLanes(s, in.result, at, in.n);
  const uint32_t* regs = s.regs;
  writeLanes<uint32_t>(s, in.result, in.n, [=](uint32_t c, uint32_t l) {
    return regs[pointer[l] + c * kLanes + l];
  });
}

void opStoreDynamic(ExecState& s, const Instruction& in) {
  const uint32_t* pointer = s.creg<uint32_t>(in.result);
  const uint32_t* value = s.creg<uint32_t>(in.a);
  if (const uint32_t at = uniformWord(s, pointer); at != kNotUniform) return copyMasked(s, at, in.a, in.n, s.active);
  for (uint32_t l = 0; l < kLanes; ++l) {
    if (!laneIn(s.active, l)) continue;
    for (uint32_t c = 0; c < in.n; ++c) s.regs[pointer[l] + c * kLanes + l] = value[c * kLanes + l];
  }
}

// Pointer arithmetic for a dynamic access chain. extra: base kind (0 static, 1 register),
// base value, constant word offset, then (index register, element words, last index)
// per dynamic index.
void opAccessChain(ExecState& s, const Instruction& in) {
  const uint32_t* e = s.module->extra.data() + in.extra;
  uint32_t* out = s.reg<uint32_t>(in.result);
  uint32_t address[kLanes];
  if (e[0] == 0) {
    for (uint32_t l = 0; l < kLanes; ++l) address[l] = e[1] + e[2] * kLanes;
  } else {
    const uint32_t* base = s.creg<uint32_t>(e[1]);
    for (uint32_t l = 0; l < kLanes; ++l) address[l] = base[l] + e[2] * kLanes;
  }
  for (uint32_t i = 3; i + 2 < in.extraCount; i += 3) {
    const int32_t* index = s.creg<int32_t>(e[i]);
    const uint32_t stride = e[i + 1] * kLanes;
    const int32_t last = static_cast<int32_t>(e[i + 2]);
    for (uint32_t l = 0; l < kLanes; ++l)
      address[l] += static_cast<uint32_t>(std::clamp(index[l], 0, last)) * stride;
  }
  for (uint32_t l = 0; l < kLanes; ++l)
    if (laneIn(s.active, l) || !s.divergent) out[l] = address[l];
}

void lowerLoad(Decoder& d, const RawInstruction& ri) {
  uint32_t words = d.type(ri.operand(1)).words;
  Module& m = d.module();
  auto p = d.staticPointer(ri.operand(3));
  // A load from read-only memory through a constant pointer is free: the result names the
  // variable's own words (unless a phi claimed a register for the result first).
  if (p && readOnlyStorage(d.type(d.typeOf(ri.operand(3))).storageClass) &&
      m.regOf[ri.operand(2)] == kNoReg) {
    m.typeOfId[ri.operand(2)] = ri.operand(1);
    m.regOf[ri.operand(2)] = *p;
    return;
  }
  uint32_t result = d.defineResult(ri.operand(1), ri.operand(2));
  if (p) {
    Instruction& in = d.emit(ri, [](ExecState& s, const Instruction& in) {
      copyLanes(s, in.result, in.a, in.n);
    }, result);
    in.a = *p;
    in.n = words;
  } else {
    Instruction& in = d.emit(ri, opLoadDynamic, result);
    in.a = d.reg(ri.operand(3));
    in.n = words;
  }
}

// Store forwarding: `OpStore %var %v` right after the instruction that made %v, when the store
// is %v's only use, lets that instruction write %var's words itself. Only for composite
// construction (vec4(color, 1.0) into an output, the commonest store): it reads only its
// pieces, which must not overlap the variable, and its copies honour divergence as the
// store's masked copy does. Only in an entry point with one return, though: where no lane has
// diverged a copy writes every lane, which in a function called by some lanes, or after some
// lanes returned early from main, would overwrite the others' variables (registers do not
// matter: those lanes never read the callee's again).
bool forwardIntoStore(Decoder& d, uint32_t valueId, uint32_t valueReg, uint32_t target, uint32_t words) {
  Module& m = d.module();
  if (!d.forwardStores) return false;
  if (valueId >= d.uses.size() || d.uses[valueId] != 1) return false;
  if (m.instructions.size() <= d.blockStart) return false;  // nothing before it in this block
  Instruction& last = m.instructions.back();
  if (last.handler != concatenateHandler() || last.result != valueReg || last.resultId != valueId) return false;
  const uint32_t end = target + words * uint32_t(kLanes);
  const uint32_t* pieces = m.extra.data() + last.extra;
  for (uint32_t i = 0; i < last.extraCount; i += 2)
    if (pieces[i] < end && target < pieces[i] + pieces[i + 1] * uint32_t(kLanes)) return false;
  last.result = target;
  m.regOf[valueId] = target;  // the value now lives in the variable (debugger, traces)
  return true;
}

void lowerStore(Decoder& d, const RawInstruction& ri, uint32_t pointerId, uint32_t valueReg) {
  uint32_t words = d.type(d.pointeeType(pointerId)).words;
  if (auto p = d.staticPointer(pointerId)) {
    if (ri.op == spv::OpStore && forwardIntoStore(d, ri.operand(2), valueReg, *p, words)) return;
    Instruction& in = d.emit(ri, opStoreStatic, *p);
    in.a = valueReg;
    in.n = words;
  } else {
    Instruction& in = d.emit(ri, opStoreDynamic, d.reg(pointerId));
    in.a = valueReg;
    in.n = words;
  }
}

void lowerAccessChain(Decoder& d, const RawInstruction& ri) {
  uint32_t resultType = ri.operand(1), id = ri.operand(2), baseId = ri.operand(3);
  d.module().typeOfId[id] = resultType;
  uint32_t typeId = d.pointeeType(baseId);
  uint32_t constantOffset = 0;
  std::vector<uint32_t> dynamic;
  for (uint32_t i = 4; i < ri.wordCount; ++i) {
    const Type& t = d.type(typeId);
    bool isConstant = false;
    uint32_t value = d.constantValue(ri.w[i], &isConstant);
    if (t.kind == TypeKind::Struct) {
      constantOffset += t.memberOffsets[value];
      typeId = t.members[value];
      continue;
    }
    uint32_t elementWords = t.kind == TypeKind::Vector ? 1 : d.type(t.element).words;
    uint32_t last = t.count ? t.count - 1 : 0;
    if (isConstant) {
      constantOffset += std::min(value, last) * elementWords;
    } else {
      dynamic.insert(dynamic.end(), {d.reg(ri.w[i]), elementWords, last});
    }
    typeId = t.element;
  }
  auto base = d.staticPointer(baseId);
  if (base && dynamic.empty()) {
    d.setStaticPointer(id, *base + constantOffset * kLanes);
    return;
  }
  std::vector<uint32_t> extra = {base ? 0u : 1u, base ? *base : d.reg(baseId), constantOffset};
  extra.insert(extra.end(), dynamic.begin(), dynamic.end());
  Instruction& in = d.emit(ri, opAccessChain, d.reg(id));
  in.extra = d.addExtra(extra);
  in.extraCount = static_cast<uint32_t>(extra.size());
}

void lowerFunctionVariable(Decoder& d, const RawInstruction& ri) {
  Module& m = d.module();
  uint32_t pointerType = ri.operand(1), id = ri.operand(2);
  uint32_t words = d.type(d.type(pointerType).element).words;
  m.typeOfId[id] = pointerType;
  uint32_t offset = d.allocate(words);
  d.setStaticPointer(id, offset);
  // Locals start at zero on every run, so no value can leak between batches.
  m.perRunInit.push_back({offset, std::vector<uint32_t>(words, 0)});
  if (ri.wordCount > 4) lowerStore(d, ri, id, d.reg(ri.operand(4)));
}

}  // namespace

bool lowerMemory(Decoder& d, const RawInstruction& ri) {
  switch (ri.op) {
    case spv::OpVariable:
      lowerFunctionVariable(d, ri);
      return true;
    case spv::OpLoad:
      lowerLoad(d, ri);
      return true;
    case spv::OpStore:
      lowerStore(d, ri, ri.operand(1), d.reg(ri.operand(2)));
      return true;
    case spv::OpCopyMemory: {
      // Load into a scratch register, then store.
      uint32_t words = d.type(d.pointeeType(ri.operand(2))).words;
      uint32_t scratch = d.allocate(words);
      if (auto p = d.staticPointer(ri.operand(2))) {
        Instruction& in = d.emit(ri, [](ExecState& s, const Instruction& in) {
          copyLanes(s, in.result, in.a, in.n);
        }, scratch);
        in.a = *p;
        in.n = words;
      } else {
        Instruction& in = d.emit(ri, opLoadDynamic, scratch);
        in.a = d.reg(ri.operand(2));
        in.n = words;
      }
      lowerStore(d, ri, ri.operand(1), scratch);
      return true;
    }
    case spv::OpAccessChain:
    case spv::OpInBoundsAccessChain:
      lowerAccessChain(d, ri);
      return true;
    default:
      return false;
  }
}

}  // namespace pipette::interp
