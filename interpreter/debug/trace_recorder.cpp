// The trace recorder: turns the hook's instruction, edge and call events into each recorded
// lane's steps and changes, and watches for the diagnoses (first NaN, unset reads, divergence)
// while the values are in the registers.
#include "interpreter/debug/trace_recorder.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <tuple>
#include <spirv/unified1/spirv.hpp>

#include "interpreter/debug/glsl_builtins.hpp"
#include "interpreter/exec_state.hpp"

namespace pipette::interp::debug {

namespace {

constexpr size_t kMaxNanOrigins = 16;

bool isDerivative(uint32_t opcode) {
  switch (static_cast<spv::Op>(opcode)) {
    case spv::OpDPdx: case spv::OpDPdy: case spv::OpFwidth: case spv::OpDPdxFine: case spv::OpDPdyFine:
    case spv::OpFwidthFine: case spv::OpDPdxCoarse: case spv::OpDPdyCoarse: case spv::OpFwidthCoarse:
    case spv::OpImageSampleImplicitLod: case spv::OpImageSampleDrefImplicitLod:
    case spv::OpImageSampleProjImplicitLod: case spv::OpImageSampleProjDrefImplicitLod:
    case spv::OpImageQueryLod:
      return true;
    default:
      return false;
  }
}

// Instructions whose result only passes on a value from memory or from a callee: a NaN in it
// was produced elsewhere (and reported there, or came in as an input or uniform).
bool passesValuesOn(uint32_t opcode) {
  switch (static_cast<spv::Op>(opcode)) {
    case spv::OpLoad: case spv::OpCopyMemory: case spv::OpFunctionCall: case spv::OpPhi:
    case spv::OpVariable: case spv::OpStore:
      return true;
    default:
      return false;
  }
}

bool sameLine(const Module& m, uint32_t a, uint32_t b) {
  return m.lines[a].fileIndex == m.lines[b].fileIndex && m.lines[a].line == m.lines[b].line;
}

}  // namespace

struct TraceRecorder::LaneState {
  LaneRecording* rec = nullptr;
  uint32_t index = 0;  // in Recording::lanes
  uint32_t lane = 0;   // in the batch
  std::vector<uint32_t> frameStack;
  bool pendingStep = true;  // the next instruction begins a step whatever its line
  bool done = false;        // discarded: it executes nothing more
  std::vector<uint8_t> written;        // per variable word (LaneRecording::initialOffset_)
  std::vector<uint8_t> unsetReported;  // per variable
  std::vector<uint32_t> nanSites;      // instructions already reported
  int32_t edgeTarget = -1;             // where the current terminator sent the lane
  struct PendingWrite {
    bool pending = false;
    uint32_t storage, offset, words, variable, viewOffset;
    TypePath path;
    std::vector<uint32_t> before;
  } write;

  Step* step() { return rec->steps.empty() ? nullptr : &rec->steps.back(); }
  uint32_t word(const ExecState& s, const Variable& v, uint32_t i) const {
    return s.regs[v.reg + i * uint32_t(kLanes) + lane];
  }
};

TraceRecorder::TraceRecorder(std::shared_ptr<const Module> module, uint32_t lane)
    : module_(std::move(module)), info_(*module_->debugInfo) {
  recording_.module = module_;
  const bool quad = module_->stage == Stage::Fragment;
  const uint32_t first = quad ? (lane & ~3u) : lane, count = quad ? 4 : 1;
  recording_.chosen = lane - first;
  recording_.lanes.resize(count);
  for (uint32_t i = 0; i < count; ++i) {
    auto l = std::make_unique<LaneState>();
    l->rec = &recording_.lanes[i];
    l->rec->module_ = module_.get();
    l->rec->lane = first + i;
    l->index = i;
    l->lane = first + i;
    lanes_.push_back(std::move(l));
  }
}

TraceRecorder::~TraceRecorder() = default;

bool TraceRecorder::active(const ExecState& s, const LaneState& l) const {
  return started_ && !ended_ && !l.done && laneIn(s.active, l.lane);
}

void TraceRecorder::snapshot(const ExecState& s, LaneState& l, std::vector<uint32_t>& out) const {
  out.clear();
  for (const Variable& v : info_.variables)
    if (v.home == Variable::Home::Register)
      for (uint32_t i = 0; i < v.type.words; ++i) out.push_back(l.word(s, v, i));
}

// The run begins (the entry point is entered): every variable's words as the run starts.
void TraceRecorder::beginRun(const ExecState& s) {
  started_ = true;
  for (auto& lp : lanes_) {
    LaneState& l = *lp;
    LaneRecording& r = *l.rec;
    r.helper = laneIn(s.helpers, l.lane);
    r.initialOffset_.assign(info_.variables.size(), ~0u);
    uint32_t at = 0;
    for (uint32_t v = 0; v < info_.variables.size(); ++v)
      if (info_.variables[v].home == Variable::Home::Register) {
        r.initialOffset_[v] = at;
        at += info_.variables[v].type.words;
      }
    snapshot(s, l, r.initial_);
    r.changesOf_.assign(info_.variables.size(), {});
    l.written.assign(r.initial_.size(), 0);
    l.unsetReported.assign(info_.variables.size(), 0);
    for (uint32_t v = 0; v < info_.variables.size(); ++v) {
      const Variable& var = info_.variables[v];
      if (r.initialOffset_[v] == ~0u || !var.initialized) continue;
      std::fill_n(l.written.begin() + r.initialOffset_[v], var.type.words, 1);
      if ((var.role == VariableRole::Input || var.role == VariableRole::Uniform) && !l.done &&
          hasNanOrInf(var.type, std::span<const uint32_t>(r.initial_).subspan(r.initialOffset_[v], var.type.words)))
        r.nanOrigins.push_back({0, ~0u, v, var.role == VariableRole::Input ? "input" : "uniform", false, {},
                                {var.type, std::vector<uint32_t>(r.initial_.begin() + r.initialOffset_[v],
                                                                 r.initial_.begin() + r.initialOffset_[v] + var.type.words)}});
    }
  }
}

// The run ends: the registers' final words, and a check that the changes recorded add up to them.
void TraceRecorder::endRun(const ExecState& s) {
  for (auto& lp : lanes_) {
    LaneState& l = *lp;
    LaneRecording& r = *l.rec;
    snapshot(s, l, r.final_);
    if (r.outcome == Outcome::Running) r.outcome = r.steps.empty() ? Outcome::NotRun : Outcome::Returned;
    // A discarded lane's registers, or those of a lane never launched, may take writes made
    // for every lane (SSA values, composites built in place): they are not its values.
    if (r.outcome != Outcome::Returned) continue;
    const uint64_t end = std::numeric_limits<uint64_t>::max();
    for (uint32_t v = 0; v < info_.variables.size(); ++v) {
      if (r.initialOffset_[v] == ~0u) continue;
      std::vector<uint32_t> recorded = r.storageWords(v, end);
      if (!std::equal(recorded.begin(), recorded.end(), r.final_.begin() + r.initialOffset_[v]))
        r.inconsistent.push_back(v);
    }
  }
  ended_ = true;
}

Recording TraceRecorder::finish(const RunResult& result) {
  recording_.result = result;
  for (LaneRecording& r : recording_.lanes)
    if (r.outcome == Outcome::Running)
      r.outcome = r.steps.empty() ? Outcome::NotRun : result.ok ? Outcome::Returned : Outcome::Failed;
  return std::move(recording_);
}

void TraceRecorder::onCall(const ExecState& s, uint32_t function, LaneMask lanes, uint32_t depth) {
  if (depth == 0 && !started_) beginRun(s);
  if (!started_ || ended_) return;
  const Function& f = module_->functions[function];
  const uint32_t first = module_->blocks[f.firstBlock].firstInstruction;
  for (auto& lp : lanes_) {
    LaneState& l = *lp;
    if (l.done || !laneIn(lanes, l.lane)) continue;
    LaneRecording& r = *l.rec;
    CallFrame frame;
    frame.function = function;
    frame.depth = depth;
    frame.parent = l.frameStack.empty() ? ~0u : l.frameStack.back();
    frame.callStep = r.steps.empty() ? ~0u : uint32_t(r.steps.size() - 1);
    frame.entryStep = uint32_t(r.steps.size());
    for (uint32_t p : info_.functions[function].parameters) {
      const Variable& v = info_.variables[p];
      uint32_t word = 0;
      const Variable* target = v.home == Variable::Home::PointerParameter
                                   ? info_.variableAt(s.regs[v.reg + l.lane], &word) : nullptr;
      if (target) frame.aliases.push_back({p, uint32_t(info_.indexOf(target)), word});
    }
    r.frames.push_back(std::move(frame));
    l.frameStack.push_back(uint32_t(r.frames.size() - 1));
    beginStep(l, s, StepKind::Entry, first, info_.functions[function].declarationLine);
    // Parameters passed by value are bound now: changes of the entry step.
    for (uint32_t p : info_.functions[function].parameters) {
      const Variable& v = info_.variables[p];
      if (v.home != Variable::Home::Register) continue;
      l.write = {true, p, 0, v.type.words, p, 0, pathOf(v.type, 0, v.type.words), r.storageWords(p, clock_)};
      recordWrite(l, s);
    }
    l.pendingStep = true;
  }
}

void TraceRecorder::onReturn(const ExecState& s, uint32_t function, uint32_t depth) {
  if (!started_ || ended_) return;
  for (auto& lp : lanes_) {
    LaneState& l = *lp;
    if (l.frameStack.empty() || l.rec->frames[l.frameStack.back()].function != function) continue;
    l.rec->frames[l.frameStack.back()].exitStep = uint32_t(l.rec->steps.size() - 1);
    l.frameStack.pop_back();
    l.pendingStep = true;
  }
  if (depth == 0) endRun(s);
}

void TraceRecorder::onEdge(const ExecState&, uint32_t, uint32_t from, uint32_t to, LaneMask lanes) {
  for (auto& lp : lanes_) {
    if (!laneIn(lanes, lp->lane)) continue;
    lp->edgeTarget = int32_t(to);
    if (to <= from) lp->pendingStep = true;  // a loop's next iteration is a statement again
  }
}

void TraceRecorder::beginStep(LaneState& l, const ExecState& s, StepKind kind, uint32_t instruction,
                              uint32_t line) {
  LaneRecording& r = *l.rec;
  Step step;
  step.kind = kind;
  step.line = line;
  step.function = info_.instructions[instruction].function;
  step.block = info_.instructions[instruction].block;
  step.frame = l.frameStack.back();
  step.depth = r.frames[step.frame].depth;
  step.instruction = instruction;
  step.time = clock_;
  step.firstChange = uint32_t(r.changes.size());
  for (const auto& other : lanes_)
    if (active(s, *other)) step.lanesTogether |= uint8_t(1u << other->index);
  r.steps.push_back(step);
}

void TraceRecorder::maybeBeginStep(LaneState& l, const ExecState& s, const Instruction& in, uint32_t instruction) {
  const Step* current = l.step();
  bool begin = l.pendingStep || !current;
  StepKind kind = StepKind::Statement;
  switch (static_cast<spv::Op>(in.opcode)) {
    case spv::OpReturn: case spv::OpReturnValue: kind = StepKind::Return; begin = true; break;
    case spv::OpKill: case spv::OpTerminateInvocation: kind = StepKind::Discard; begin = true; break;
    case spv::OpDemoteToHelperInvocation: kind = StepKind::Demote; begin = true; break;
    default: break;
  }
  uint32_t line = in.sourceLine;
  if (line == 0) line = current ? current->line : 0;
  else if (current && !sameLine(*module_, line, current->line)) begin = true;
  l.pendingStep = false;
  if (!begin) return;
  beginStep(l, s, kind, instruction, line);
  if (in.opcode == spv::OpReturnValue) {
    LaneRecording& r = *l.rec;
    r.steps.back().returnValue = uint32_t(r.words.size());
    for (uint32_t c = 0; c < in.n; ++c) r.words.push_back(s.regs[in.a + c * uint32_t(kLanes) + l.lane]);
  }
}

void TraceRecorder::beforeInstruction(const ExecState& s, const Instruction& in, uint32_t) {
  if (!started_ || ended_) return;
  ++clock_;
  const uint32_t k = static_cast<uint32_t>(&in - module_->instructions.data());
  for (auto& lp : lanes_) {
    LaneState& l = *lp;
    l.edgeTarget = -1;
    if (!active(s, l)) continue;
    maybeBeginStep(l, s, in, k);
    checkRead(l, s, k);
    prepareWrite(l, s, k);
  }
  if (isDerivative(in.opcode)) noteDerivative(s, in, k);
}

void TraceRecorder::afterInstruction(const ExecState& s, const Instruction& in, uint32_t) {
  if (!started_ || ended_) return;
  const uint32_t k = static_cast<uint32_t>(&in - module_->instructions.data());
  for (auto& lp : lanes_) {
    LaneState& l = *lp;
    if (!active(s, l)) continue;
    if (l.write.pending) recordWrite(l, s);
    checkNan(l, s, in, k);
    if (in.opcode == spv::OpFunctionCall) l.pendingStep = true;  // back in the caller
    if (in.opcode == spv::OpKill || in.opcode == spv::OpTerminateInvocation) {
      l.done = true;
      l.rec->outcome = Outcome::Discarded;
    }
  }
  if (in.opcode == spv::OpBranchConditional || in.opcode == spv::OpSwitch) noteBranch(s, in, k);
}

// The variable (and the word in it) an access reaches for this lane: at a fixed register, or
// at the address the lane's pointer register holds.
const Variable* TraceRecorder::accessed(const ExecState& s, const LaneState& l, const MemoryAccess& access,
                                        uint32_t* word) const {
  if (access.kind == MemoryAccess::Kind::None) return nullptr;
  const uint32_t address = access.kind == MemoryAccess::Kind::Static ? access.reg : s.regs[access.reg + l.lane];
  return info_.variableAt(address, word);
}

// How the running code names words [word, word + words) of variable `storage`: through a
// pointer parameter of the current call that points at them, or as the variable itself; and
// the words' offset within that.
std::pair<uint32_t, uint32_t> TraceRecorder::viewOf(const LaneState& l, uint32_t storage, uint32_t word,
                                                    uint32_t words) const {
  for (const CallFrame::Alias& a : l.rec->frames[l.frameStack.back()].aliases)
    if (a.storage == storage && word >= a.offset && word + words <= a.offset + info_.variables[a.parameter].type.words)
      return {a.parameter, word - a.offset};
  return {storage, word};
}

// The variable words the instruction is about to write for this lane, named as the running
// function names them (through a pointer parameter if it points there), and their old value.
void TraceRecorder::prepareWrite(LaneState& l, const ExecState& s, uint32_t instruction) {
  const MemoryAccess& w = info_.instructions[instruction].write;
  uint32_t word = 0;
  const Variable* target = accessed(s, l, w, &word);
  if (!target) return;
  LaneState::PendingWrite& p = l.write;
  p.storage = uint32_t(info_.indexOf(target));
  std::tie(p.variable, p.viewOffset) = viewOf(l, p.storage, word, w.words);
  p.path = pathOf(info_.variables[p.variable].type, p.viewOffset, w.words);
  p.offset = word - p.viewOffset + p.path.offset;  // the part's words, widened to whole members
  p.words = p.path.words;
  p.before.resize(p.words);
  for (uint32_t i = 0; i < p.words; ++i) p.before[i] = l.word(s, *target, p.offset + i);
  p.pending = true;
}

void TraceRecorder::recordWrite(LaneState& l, const ExecState& s) {
  LaneState::PendingWrite& p = l.write;
  p.pending = false;
  LaneRecording& r = *l.rec;
  const Variable& storage = info_.variables[p.storage];
  Change c;
  c.variable = p.variable;
  c.storage = p.storage;
  c.offset = p.offset;
  c.words = p.words;
  c.viewOffset = p.path.offset;
  c.path = p.path.path;
  c.type = p.path.type;
  c.time = clock_;
  c.before = uint32_t(r.words.size());
  r.words.insert(r.words.end(), p.before.begin(), p.before.end());
  c.after = uint32_t(r.words.size());
  for (uint32_t i = 0; i < p.words; ++i) r.words.push_back(l.word(s, storage, p.offset + i));
  const auto written = l.written.begin() + r.initialOffset_[p.storage] + p.offset;
  c.wasDefined = std::all_of(written, written + p.words, [](uint8_t w) { return w != 0; });
  std::fill_n(written, p.words, 1);
  r.changesOf_[p.storage].push_back(uint32_t(r.changes.size()));
  r.changes.push_back(std::move(c));
  r.steps.back().changeCount++;
}

// A read of variable words that nothing has written yet (GLSL leaves them undefined).
void TraceRecorder::checkRead(LaneState& l, const ExecState& s, uint32_t instruction) {
  const MemoryAccess& read = info_.instructions[instruction].read;
  uint32_t word = 0;
  const Variable* source = accessed(s, l, read, &word);
  if (!source) return;
  const uint32_t v = uint32_t(info_.indexOf(source));
  LaneRecording& r = *l.rec;
  if (l.unsetReported[v] || r.initialOffset_[v] == ~0u) return;
  const auto first = l.written.begin() + r.initialOffset_[v] + word;
  const auto end = first + std::min(read.words, source->type.words - word);
  auto unset = std::find(first, end, uint8_t(0));
  if (unset == end) return;
  const uint32_t unsetWord = word + uint32_t(unset - first);
  const uint32_t count = uint32_t(std::find(unset, end, uint8_t(1)) - unset);
  l.unsetReported[v] = 1;
  UnsetRead u{uint32_t(r.steps.size() - 1), instruction, v, ""};
  uint32_t viewOffset = 0;
  std::tie(u.variable, viewOffset) = viewOf(l, v, unsetWord, count);
  const TypePath path = pathOf(info_.variables[u.variable].type, viewOffset, count);
  u.path = path.path;
  // Some components of a vector: name them as a swizzle (part.yz).
  if (path.type->kind == GlslType::Kind::Vector && count < path.words)
    u.path += "." + std::string("xyzw").substr(viewOffset - path.offset, count);
  r.unsetReads.push_back(std::move(u));
}

// Where a NaN or an infinity is first made: a result holding one from operands that hold none.
void TraceRecorder::checkNan(LaneState& l, const ExecState& s, const Instruction& in, uint32_t instruction) {
  LaneRecording& r = *l.rec;
  const InstructionInfo& info = info_.instructions[instruction];
  if (!in.resultId || passesValuesOn(info.opcode) || r.nanOrigins.size() >= kMaxNanOrigins) return;
  const Module& m = *module_;
  // The common case first, cheaply: an int or bool result, or float words all finite.
  const Type& resultType = m.types[m.typeOfId[in.resultId]];
  const uint32_t resultReg = m.regOf[in.resultId];
  if (resultReg == ~0u || resultType.kind == TypeKind::Pointer) return;
  if (resultType.scalar != ScalarKind::Float && resultType.scalar != ScalarKind::None) return;
  if (resultType.scalar == ScalarKind::Float) {
    bool finite = true;
    for (uint32_t c = 0; c < resultType.words && finite; ++c)
      finite = std::isfinite(std::bit_cast<float>(s.regs[resultReg + c * uint32_t(kLanes) + l.lane]));
    if (finite) return;
  }
  auto valueOf = [&](uint32_t id, Value& out) {
    const uint32_t typeId = m.typeOfId[id], reg = m.regOf[id];
    const Type& t = m.types[typeId];
    if (reg == ~0u || t.kind == TypeKind::Pointer || t.words == 0 || t.holdsOpaque) return false;
    out.type = info_.typeOf(m, typeId);
    out.words.resize(t.words);
    for (uint32_t c = 0; c < t.words; ++c) out.words[c] = s.regs[reg + c * uint32_t(kLanes) + l.lane];
    return true;
  };
  NanOrigin origin;
  if (!valueOf(in.resultId, origin.result) || !hasNanOrInf(origin.result.type, origin.result.words)) return;
  if (std::find(l.nanSites.begin(), l.nanSites.end(), instruction) != l.nanSites.end()) return;
  for (uint32_t o = 0; o < info.operandCount; ++o) {
    const uint32_t id = info_.operands[info.firstOperand + o];
    NanOrigin::Operand operand;
    if (!valueOf(id, operand.value)) continue;
    if (hasNanOrInf(operand.value.type, operand.value.words)) return;  // passed on, not made here
    auto load = info_.loadedFrom.find(id);
    if (load != info_.loadedFrom.end()) {
      const Variable& v = info_.variables[load->second.variable];
      operand.label = v.name + pathOf(v.type, load->second.offset, load->second.words).path;
    }
    origin.operands.push_back(std::move(operand));
  }
  l.nanSites.push_back(instruction);
  origin.step = uint32_t(r.steps.size() - 1);
  origin.instruction = instruction;
  origin.operation = operationName(info.opcode, info.extInstruction, &origin.infix);
  r.nanOrigins.push_back(std::move(origin));
}

void TraceRecorder::noteBranch(const ExecState& s, const Instruction& in, uint32_t instruction) {
  DivergenceNote note;
  note.instruction = instruction;
  std::vector<int32_t> seen;
  for (auto& lp : lanes_) {
    LaneState& l = *lp;
    const bool here = started_ && !l.done && laneIn(s.active, l.lane) && l.edgeTarget >= 0;
    const uint32_t value = s.regs[in.a + l.lane];
    note.targets.push_back(here ? l.edgeTarget : -1);
    note.values.push_back(here ? int32_t(in.opcode == spv::OpBranchConditional ? (value & 1u) : value) : -1);
    if (!here) continue;
    l.rec->branches.push_back({uint32_t(l.rec->steps.size() - 1), instruction, uint32_t(l.edgeTarget),
                               (value & 1u) != 0, value});
    if (std::find(seen.begin(), seen.end(), l.edgeTarget) == seen.end()) seen.push_back(l.edgeTarget);
  }
  if (seen.size() < 2) return;
  const LaneRecording& chosen = recording_.lane();
  note.step = chosen.steps.empty() ? 0 : uint32_t(chosen.steps.size() - 1);
  recording_.divergence.push_back(std::move(note));
}

void TraceRecorder::noteDerivative(const ExecState& s, const Instruction&, uint32_t instruction) {
  if (lanes_.size() != 4) return;
  uint8_t missing = 0;
  for (const auto& l : lanes_)
    if (!active(s, *l)) missing |= uint8_t(1u << l->index);
  if (!missing) return;
  for (auto& l : lanes_)
    if (active(s, *l))
      l->rec->derivativeNotes.push_back({uint32_t(l->rec->steps.size() - 1), instruction, missing});
}

}  // namespace pipette::interp::debug
