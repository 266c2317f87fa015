// Composite instructions: construct, extract, insert, shuffle and dynamic vector indexing.
// Composites are flattened word sequences, so construction is concatenation and a constant
// extraction is a fixed word offset: OpCompositeExtract and OpCopyObject usually cost
// nothing, their result naming a part of the source's register (an SSA value never changes
// while a later use can still see it).
#include <algorithm>

#include "interpreter/lane_ops.hpp"

namespace pipette::interp {

namespace {

// extra: (source register, words) pairs, concatenated in order.
void opConcatenate(ExecState& s, const Instruction& in) {
  const uint32_t* e = s.module->extra.data() + in.extra;
  uint32_t at = in.result;
  for (uint32_t i = 0; i < in.extraCount; i += 2) {
    copyLanes(s, at, e[i], e[i + 1]);
    at += e[i + 1] * kLanes;
  }
}

void opCopy(ExecState& s, const Instruction& in) { copyLanes(s, in.result, in.a, in.n); }

// result = composite with `n` words at word offset c replaced by object b.
void opCompositeInsert(ExecState& s, const Instruction& in) {
  copyLanes(s, in.result, in.a, in.d);
  copyLanes(s, in.result + in.c * kLanes, in.b, in.n);
}

// extra: one source word address per result component (a register offset + component).
void opVectorShuffle(ExecState& s, const Instruction& in) {
  const uint32_t* e = s.module->extra.data() + in.extra;
  const uint32_t* regs = s.regs;
  writeLanes<uint32_t>(s, in.result, in.n,
                       [=](uint32_t c, uint32_t l) { return regs[e[c] + l]; });
}

void opVectorExtractDynamic(ExecState& s, const Instruction& in) {
  const uint32_t* v = s.creg<uint32_t>(in.a);
  const uint32_t* index = s.creg<uint32_t>(in.b);
  const uint32_t last = in.c - 1;
  writeLanes<uint32_t>(s, in.result, 1, [=](uint32_t, uint32_t l) {
    return v[std::min(index[l], last) * kLanes + l];
  });
}

void opVectorInsertDynamic(ExecState& s, const Instruction& in) {
  const uint32_t* v = s.creg<uint32_t>(in.a);
  const uint32_t* component = s.creg<uint32_t>(in.b);
  const uint32_t* index = s.creg<uint32_t>(in.c);
  writeLanes<uint32_t>(s, in.result, in.n, [=](uint32_t c, uint32_t l) {
    return index[l] == c ? component[l] : v[c * kLanes + l];
  });
}

// Word offset of the element an index path names within a composite type.
uint32_t pathOffset(Decoder& d, uint32_t typeId, const uint32_t* indices, uint32_t count,
                    uint32_t* elementType) {
  uint32_t offset = 0;
  for (uint32_t i = 0; i < count; ++i) {
    const Type& t = d.type(typeId);
    if (t.kind == TypeKind::Struct) {
      offset += t.memberOffsets[indices[i]];
      typeId = t.members[indices[i]];
    } else {
      offset += indices[i] * d.type(t.element).words;
      typeId = t.element;
    }
  }
  *elementType = typeId;
  return offset;
}

// Gives `id` a register that is a view into `source` at word `offset`, if no use has
// claimed a register of its own yet (a phi on a back edge may have).
bool aliasResult(Decoder& d, uint32_t typeId, uint32_t id, uint32_t source, uint32_t offset) {
  Module& m = d.module();
  m.typeOfId[id] = typeId;
  if (m.regOf[id] != kNoReg) return false;
  m.regOf[id] = d.reg(source) + offset * kLanes;
  return true;
}

}  // namespace

Handler concatenateHandler() { return opConcatenate; }

bool lowerComposite(Decoder& d, const RawInstruction& ri) {
  switch (ri.op) {
    case spv::OpCompositeConstruct: {
      // (register, words) pieces; a piece that continues the previous one in the register
      // file joins it, so vec4(v.xyz, 1.0) is one three-word copy and one one-word copy.
      std::vector<uint32_t> parts;
      for (uint32_t i = 3; i < ri.wordCount; ++i) {
        const uint32_t reg = d.reg(ri.w[i]), words = d.wordsOf(ri.w[i]);
        if (!parts.empty() && parts[parts.size() - 2] + parts.back() * kLanes == reg) {
          parts.back() += words;
          continue;
        }
        parts.push_back(reg);
        parts.push_back(words);
      }
      Instruction& in = d.emit(ri, opConcatenate, d.defineResult(ri.operand(1), ri.operand(2)));
      in.n = d.type(ri.operand(1)).words;
      in.extra = d.addExtra(parts);
      in.extraCount = static_cast<uint32_t>(parts.size());
      return true;
    }
    case spv::OpCompositeExtract: {
      uint32_t elementType = 0;
      uint32_t offset = pathOffset(d, d.typeOf(ri.operand(3)), ri.w + 4, ri.wordCount - 4,
                                   &elementType);
      if (aliasResult(d, ri.operand(1), ri.operand(2), ri.operand(3), offset)) return true;
      Instruction& in = d.emit(ri, opCopy, d.reg(ri.operand(2)));
      in.a = d.reg(ri.operand(3)) + offset * kLanes;
      in.n = d.type(ri.operand(1)).words;
      return true;
    }
    case spv::OpCopyObject: case spv::OpCopyLogical: {
      if (d.type(ri.operand(1)).kind == TypeKind::Pointer) {
        if (auto p = d.staticPointer(ri.operand(3))) {
          d.module().typeOfId[ri.operand(2)] = ri.operand(1);
          d.setStaticPointer(ri.operand(2), *p);
          return true;
        }
      } else if (aliasResult(d, ri.operand(1), ri.operand(2), ri.operand(3), 0)) {
        return true;
      }
      Instruction& in = d.emit(ri, opCopy, d.reg(ri.operand(2)));
      in.a = d.reg(ri.operand(3));
      in.n = d.type(d.typeOf(ri.operand(2))).words;
      return true;
    }
    case spv::OpCompositeInsert: {
      uint32_t elementType = 0;
      uint32_t offset = pathOffset(d, ri.operand(1), ri.w + 5, ri.wordCount - 5, &elementType);
      Instruction& in = d.emit(ri, opCompositeInsert, d.defineResult(ri.operand(1), ri.operand(2)));
      in.a = d.reg(ri.operand(4));
      in.b = d.reg(ri.operand(3));
      in.c = offset;
      in.d = d.type(ri.operand(1)).words;
      in.n = d.type(elementType).words;
      return true;
    }
    case spv::OpVectorShuffle: {
      uint32_t first = d.reg(ri.operand(3)), second = d.reg(ri.operand(4));
      uint32_t firstSize = d.wordsOf(ri.operand(3));
      std::vector<uint32_t> sources;
      for (uint32_t i = 5; i < ri.wordCount; ++i) {
        uint32_t c = ri.w[i];
        if (c == 0xffffffffu) c = 0;  // undefined component: any value will do
        sources.push_back(c < firstSize ? first + c * kLanes : second + (c - firstSize) * kLanes);
      }
      Instruction& in = d.emit(ri, opVectorShuffle, d.defineResult(ri.operand(1), ri.operand(2)));
      in.n = static_cast<uint32_t>(sources.size());
      in.extra = d.addExtra(sources);
      in.extraCount = in.n;
      return true;
    }
    case spv::OpVectorExtractDynamic: {
      Instruction& in = emitElementwise(d, ri, opVectorExtractDynamic, 2);
      in.c = d.wordsOf(ri.operand(3));
      return true;
    }
    case spv::OpVectorInsertDynamic:
      emitElementwise(d, ri, opVectorInsertDynamic, 3);
      return true;
    default:
      return false;
  }
}

}  // namespace pipette::interp
