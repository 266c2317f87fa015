// DebugSession's views (debug_session.hpp): the backtrace, scopes with values, expressions,
// a variable's history, the quad's lanes and the diagnoses, all at the cursor.
#include <algorithm>
#include <map>

#include "frontend/closest_name.hpp"
#include "interpreter/debug/diagnoses.hpp"
#include "pipeline/debugger/debug_session.hpp"

namespace pipette::debugger {

namespace dbg = pipette::interp::debug;

// Frame 0 shows the current step; a caller shows the step that made the call. At the end,
// the last step.
uint32_t DebugSession::frameStep(uint32_t frame) const {
  const dbg::LaneRecording& r = recording();
  if (r.steps.empty()) return 0;
  uint32_t step = std::min<uint32_t>(step_, uint32_t(r.steps.size() - 1));
  const std::vector<dbg::FrameView> frames = r.backtrace(step);
  if (frame == 0 || frame >= frames.size()) return step;
  const uint32_t callStep = r.frames[frames[frame - 1].frame].callStep;
  return callStep < r.steps.size() ? callStep : step;
}

std::vector<FrameInfo> DebugSession::backtrace() const {
  std::vector<FrameInfo> out;
  const dbg::LaneRecording& r = recording();
  if (r.steps.empty()) return out;
  const uint32_t step = std::min<uint32_t>(step_, uint32_t(r.steps.size() - 1));
  const std::vector<dbg::FrameView> frames = r.backtrace(step);
  for (uint32_t level = 0; level < frames.size(); ++level) {
    FrameInfo f;
    f.level = level;
    f.function = r.debugInfo().functions[frames[level].function].name;
    f.path = capture_->fileOf(frames[level].line);
    f.file = frames[level].line < r.module().lines.size() ? r.module().lines[frames[level].line].fileIndex : 0;
    f.line = capture_->lineNumberOf(frames[level].line);
    f.step = frameStep(level);
    out.push_back(std::move(f));
  }
  return out;
}

namespace {

// Whether anything had written variable `v` by `time` (or it came defined: an input, a
// uniform, a parameter, a global with an initializer).
bool definedBy(const dbg::LaneRecording& r, uint32_t v, uint64_t time) {
  if (r.debugInfo().variables[v].initialized) return true;
  for (const dbg::HistoryEntry& h : r.history(v))
    if (r.changes[h.change].time < time) return true;
  return false;
}

std::string displayName(const dbg::LaneRecording& r, const dbg::Variable& v, bool shadowed) {
  if (!shadowed || v.declarationLine >= r.module().lines.size()) return v.name;
  return v.name + "@" + std::to_string(r.module().lines[v.declarationLine].line);
}

}  // namespace

std::vector<NamedValue> DebugSession::scope(ScopeKind kind, uint32_t frame) const {
  const dbg::LaneRecording& r = recording();
  if (kind == ScopeKind::Inputs) return capture_->inputs();
  if (kind == ScopeKind::Uniforms) return capture_->uniforms();
  std::vector<NamedValue> out;
  if (kind == ScopeKind::Outputs) {
    for (NamedValue n : capture_->outputs()) {
      if (!atEnd()) {
        n.value = r.valueAt(n.variable, step_).value_or(n.value);
        n.defined = definedBy(r, n.variable, r.steps[step_].time);
      }
      out.push_back(std::move(n));
    }
    return out;
  }
  if (r.steps.empty()) return out;
  const uint32_t step = frameStep(frame);
  const bool after = atEnd() && frame == 0;  // at the end: the values the run ended with
  std::vector<dbg::ScopedVariable> vars = r.variablesInScope(step);
  // Parameters first, then locals, then globals (each in declaration order).
  auto order = [&](const dbg::ScopedVariable& sv) {
    const dbg::VariableRole role = r.debugInfo().variables[sv.variable].role;
    return role == dbg::VariableRole::Parameter ? 0 : role == dbg::VariableRole::Local ? 1 : 2;
  };
  std::stable_sort(vars.begin(), vars.end(), [&](const auto& a, const auto& b) { return order(a) < order(b); });
  for (const dbg::ScopedVariable& sv : vars) {
    const dbg::Variable& v = r.debugInfo().variables[sv.variable];
    if (v.role != dbg::VariableRole::Local && v.role != dbg::VariableRole::Parameter &&
        v.role != dbg::VariableRole::Global)
      continue;
    std::optional<dbg::Value> value = after ? r.valueAfter(sv.variable, step) : r.valueAt(sv.variable, step);
    if (!value) continue;
    NamedValue n{displayName(r, v, sv.shadowed), sv.variable, *value, sv.shadowed, true};
    n.defined = definedBy(r, sv.variable, after ? ~uint64_t(0) : r.steps[step].time);
    out.push_back(std::move(n));
  }
  return out;
}

dbg::Evaluation DebugSession::evaluate(std::string_view expression, uint32_t frame) const {
  const dbg::LaneRecording& r = recording();
  if (r.steps.empty()) return {false, {}, "the invocation ran no statement"};
  return dbg::evaluateAt(expression, r, frameStep(frame), frontend::closestName);
}

std::vector<HistoryItem> DebugSession::history(std::string_view name, std::string* error) const {
  const dbg::LaneRecording& r = recording();
  std::vector<HistoryItem> out;
  int32_t v = r.steps.empty() ? -1 : r.resolveName(name, frameStep(0));
  for (uint32_t i = 0; v < 0 && i < r.debugInfo().variables.size(); ++i)
    if (r.debugInfo().variables[i].name == name && !r.debugInfo().variables[i].temporary) v = int32_t(i);
  if (v < 0) {
    if (error) *error = "no variable '" + std::string(name) + "' in this shader";
    return out;
  }
  // How many times each line had run up to each step: one pass, as the entries are in order.
  std::map<uint32_t, uint32_t> runs;
  uint32_t counted = 0;
  for (const dbg::HistoryEntry& h : r.history(uint32_t(v))) {
    for (; counted <= h.step && counted < r.steps.size(); ++counted)
      if (r.steps[counted].kind == dbg::StepKind::Statement) ++runs[r.steps[counted].line];
    HistoryItem item;
    item.step = h.step;
    const uint32_t line = h.step < r.steps.size() ? r.steps[h.step].line : 0;
    item.path = capture_->fileOf(line);
    item.line = capture_->lineNumberOf(line);
    item.part = r.changes[h.change].path;
    item.value = h.value;
    item.iteration = std::max(1u, runs[line]);
    out.push_back(std::move(item));
  }
  return out;
}

// --- The quad --------------------------------------------------------------------------------

uint32_t DebugSession::laneCount() const { return uint32_t(capture_->recording.lanes.size()); }

bool DebugSession::selectLane(uint32_t lane, std::string* error) {
  const dbg::Recording& rec = capture_->recording;
  if (lane >= rec.lanes.size()) {
    if (error) *error = rec.lanes.size() == 1 ? "a vertex has one lane (0)" : "lanes are 0 to 3 (0 1 / 2 3 in the quad)";
    return false;
  }
  if (rec.lanes[lane].outcome == dbg::Outcome::NotRun) {
    if (error) *error = "lane " + std::to_string(lane) + " was not run";
    return false;
  }
  const dbg::LaneRecording& from = recording();
  const uint64_t time = step_ < from.steps.size() ? from.steps[step_].time : ~uint64_t(0);
  lane_ = lane;
  const uint32_t at = recording().stepAtTime(time);
  step_ = at < recording().steps.size() ? at : (time == ~uint64_t(0) ? uint32_t(recording().steps.size()) : 0);
  return true;
}

std::vector<QuadLaneInfo> DebugSession::quad() const {
  const dbg::Recording& rec = capture_->recording;
  std::vector<QuadLaneInfo> out;
  const dbg::LaneRecording& here = recording();
  const uint64_t time = step_ < here.steps.size() ? here.steps[step_].time : ~uint64_t(0);
  const dbg::LaneRecording& chosen = rec.lane();
  const uint32_t chosenQuadLane = chosen.lane % 4;
  const float ox = capture_->fragCoord.x - float(chosenQuadLane & 1u), oy = capture_->fragCoord.y - float(chosenQuadLane >> 1);
  for (uint32_t i = 0; i < rec.lanes.size(); ++i) {
    const dbg::LaneRecording& l = rec.lanes[i];
    QuadLaneInfo q;
    q.index = i;
    q.current = i == lane_;
    q.helper = l.helper;
    q.notRun = l.outcome == dbg::Outcome::NotRun;
    const uint32_t at = l.stepAtTime(time);
    for (const dbg::Step& s : l.steps)
      if (s.kind == dbg::StepKind::Discard && s.time <= time) q.discarded = true;
    q.together = step_ < here.steps.size() && ((here.steps[step_].lanesTogether >> i) & 1u);
    if (q.notRun) q.location = "not run";
    else if (time == ~uint64_t(0)) q.location = "ended";
    else if (at >= l.steps.size()) q.location = "not started";
    else q.location = dbg::describeLine(l.module(), l.steps[at].line);
    q.fragCoord = glm::vec4(ox + float(i & 1u), oy + float(i >> 1), capture_->fragCoord.z, capture_->fragCoord.w);
    out.push_back(std::move(q));
  }
  return out;
}

// --- Diagnoses -------------------------------------------------------------------------------

std::vector<std::string> DebugSession::nanDiagnoses() const {
  std::vector<std::string> out;
  for (const dbg::NanOrigin& o : recording().nanOrigins) out.push_back(dbg::describe(recording(), o));
  return out;
}

std::vector<std::string> DebugSession::unsetReadDiagnoses() const {
  std::vector<std::string> out;
  for (const dbg::UnsetRead& u : recording().unsetReads) out.push_back(dbg::describe(recording(), u));
  return out;
}

std::vector<std::string> DebugSession::divergenceDiagnoses() const {
  std::vector<std::string> out;
  for (const dbg::DivergenceNote& d : capture_->recording.divergence) out.push_back(dbg::describe(capture_->recording, d));
  for (const dbg::DerivativeNote& d : recording().derivativeNotes) out.push_back(dbg::describe(recording(), d));
  return out;
}

std::vector<std::string> DebugSession::diagnoses() const {
  std::vector<std::string> out = nanDiagnoses();
  for (std::string& s : unsetReadDiagnoses()) out.push_back(std::move(s));
  for (std::string& s : divergenceDiagnoses()) out.push_back(std::move(s));
  return out;
}

std::vector<dbg::LineCount> DebugSession::lineCounts() const {
  std::vector<dbg::LineCount> out;
  for (dbg::LineCount c : recording().lineCounts()) {
    c.line = capture_->sourceMap.toStudent(c.line);
    if (c.line) out.push_back(c);
  }
  return out;
}

}  // namespace pipette::debugger
