// Function calls and the non-terminator control instructions (demote, helper queries).
// Branches, switches, returns and kills are terminators, run by executor.cpp.
#include "interpreter/executor.hpp"
#include "interpreter/lane_ops.hpp"

namespace pipette::interp {

namespace {

constexpr uint32_t kStaticPointerArg = ~0u;

// extra: (parameter register, source, words or kStaticPointerArg) per argument. A value, or
// the words a homed pointer parameter reads, is copied for the calling lanes (a parameter is
// a variable the debugger shows); a pointer known when decoding is the same in every lane.
void opFunctionCall(ExecState& s, const Instruction& in) {
  const Module& m = *s.module;
  const uint32_t* e = m.extra.data() + in.extra;
  for (uint32_t i = 0; i + 2 < in.extraCount; i += 3) {
    if (e[i + 2] == kStaticPointerArg) {
      uint32_t* param = s.reg<uint32_t>(e[i]);
      for (uint32_t l = 0; l < kLanes; ++l) param[l] = e[i + 1];
    } else {
      copyMasked(s, e[i], e[i + 1], e[i + 2], s.active);
    }
  }
  ++s.callDepth;
  executeFunction(s, in.a, s.active);
  --s.callDepth;
  const Function& f = m.functions[in.a];
  if (f.returnWords && in.n) copyLanes(s, in.result, f.returnReg, f.returnWords);
}

// OpDemoteToHelperInvocation: the lane keeps running (for its neighbours' derivatives) but
// its outputs no longer count.
void opDemote(ExecState& s, const Instruction&) { s.demoted |= s.active; }

void opIsHelperInvocation(ExecState& s, const Instruction& in) {
  const LaneMask helpers = s.helpers | s.demoted;
  writeLanes<uint32_t>(s, in.result, 1,
                       [=](uint32_t, uint32_t l) { return laneIn(helpers, l) ? 1u : 0u; });
}

void opNothing(ExecState&, const Instruction&) {}

}  // namespace

void lowerFunctionCall(Decoder& d, const RawInstruction& ri, uint32_t callee) {
  const Function& f = d.module().functions[callee];
  std::vector<uint32_t> args;
  for (uint32_t i = 4; i < ri.wordCount; ++i) {
    uint32_t p = i - 4;
    if (p >= f.parameterRegs.size()) break;
    args.push_back(f.parameterRegs[p]);
    if (f.parameterPassing[p] == ParameterPassing::Home) {
      auto sp = d.staticPointer(ri.w[i]);
      if (!sp) {
        d.refuse(ri, "internal error: the argument of a homed parameter is not known when decoding");
        return;
      }
      args.push_back(*sp);
      args.push_back(f.parameterWords[p]);
    } else if (f.parameterPassing[p] == ParameterPassing::Pointer) {
      if (auto sp = d.staticPointer(ri.w[i])) {
        args.push_back(*sp);
        args.push_back(kStaticPointerArg);
      } else {
        args.push_back(d.reg(ri.w[i]));
        args.push_back(1);
      }
    } else {
      args.push_back(d.reg(ri.w[i]));
      args.push_back(f.parameterWords[p]);
    }
  }
  bool hasResult = d.type(ri.operand(1)).kind != TypeKind::Void;
  uint32_t result = hasResult ? d.defineResult(ri.operand(1), ri.operand(2)) : 0;
  Instruction& in = d.emit(ri, opFunctionCall, result);
  in.a = callee;
  in.n = hasResult ? f.returnWords : 0;
  in.extra = d.addExtra(args);
  in.extraCount = static_cast<uint32_t>(args.size());
}

bool lowerMiscellaneous(Decoder& d, const RawInstruction& ri) {
  switch (ri.op) {
    case spv::OpDemoteToHelperInvocation:
      d.module().usesDiscard = true;
      d.emit(ri, opDemote);
      return true;
    case spv::OpIsHelperInvocationEXT:
      d.emit(ri, opIsHelperInvocation, d.defineResult(ri.operand(1), ri.operand(2)));
      return true;
    case spv::OpExtInst:
      for (uint32_t set : d.ignoredExtSets)
        if (ri.operand(3) == set) {
          d.module().typeOfId[ri.operand(2)] = ri.operand(1);
          return true;  // NonSemantic debug information: nothing to execute
        }
      return false;
    case spv::OpSource: case spv::OpSourceContinued: case spv::OpSourceExtension:
    case spv::OpName: case spv::OpMemberName: case spv::OpString: case spv::OpModuleProcessed:
      return true;
    case spv::OpMemoryBarrier: case spv::OpControlBarrier:
      d.emit(ri, opNothing);
      return true;
    default:
      return false;
  }
}

}  // namespace pipette::interp
