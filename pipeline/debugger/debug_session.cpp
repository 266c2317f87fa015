// DebugSession (debug_session.hpp): every command is a look-up in the recording. Stepping
// moves a step index; breakpoints are the Statement steps at their bound line, in the order
// the run reached them, filtered by their condition evaluated with the values of that step.
#include "pipeline/debugger/debug_session.hpp"

#include <algorithm>
#include <charconv>
#include <map>

#include "frontend/closest_name.hpp"
#include "interpreter/debug/diagnoses.hpp"

namespace pipette::debugger {

namespace dbg = pipette::interp::debug;

namespace {

std::string suggest(std::string_view name, const std::vector<std::string>& candidates) {
  return frontend::closestName(name, candidates);
}

bool parseLine(std::string_view text, uint32_t& line) {
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), line);
  return !text.empty() && ec == std::errc() && ptr == text.data() + text.size() && line > 0;
}

}  // namespace

DebugSession::DebugSession(std::shared_ptr<const Capture> capture) : capture_(std::move(capture)) {
  lane_ = capture_->recording.chosen;
}

const dbg::LaneRecording& DebugSession::recording() const { return capture_->recording.lanes[lane_]; }

bool DebugSession::atEnd() const { return step_ >= recording().steps.size(); }

Location DebugSession::locationOf(uint32_t step) const {
  const dbg::LaneRecording& r = recording();
  Location l;
  l.step = step;
  if (step >= r.steps.size()) {
    l.atEnd = true;
    l.step = uint32_t(r.steps.size());
    return l;
  }
  const dbg::Step& s = r.steps[step];
  const interp::Module& m = r.module();
  l.kind = s.kind;
  l.depth = s.depth;
  l.function = s.function < r.debugInfo().functions.size() ? r.debugInfo().functions[s.function].name : "";
  if (s.line && s.line < m.lines.size()) {
    l.file = m.lines[s.line].fileIndex;
    l.path = capture_->fileOf(s.line);
    l.line = capture_->lineNumberOf(s.line);
    l.text = capture_->sourceText(l.file, l.line);
  }
  return l;
}

std::vector<std::string> DebugSession::sourceLines(uint32_t file) const {
  return file < capture_->sourceLines.size() ? capture_->sourceLines[file] : std::vector<std::string>{};
}

std::string DebugSession::outcome() const {
  const dbg::LaneRecording& r = recording();
  switch (r.outcome) {
    case dbg::Outcome::Returned: return "returned";
    case dbg::Outcome::Discarded: {
      for (const dbg::Step& s : r.steps)
        if (s.kind == dbg::StepKind::Discard) return "discarded at " + dbg::describeLine(r.module(), s.line);
      return "discarded";
    }
    case dbg::Outcome::Failed: return "failed: " + capture_->recording.result.error;
    case dbg::Outcome::NotRun: return "not run (outside the batch)";
    case dbg::Outcome::Running: break;
  }
  return "still running (the recording ended early)";
}

// --- Moving ----------------------------------------------------------------------------------

namespace {

StopEvent stopped(StopReason reason) {
  StopEvent e;
  e.reason = reason;
  return e;
}

}  // namespace

StopEvent DebugSession::stepIn() {
  const uint32_t n = uint32_t(recording().steps.size());
  if (step_ + 1 >= n) return step_ = n, stopped(StopReason::End);
  ++step_;
  return stopped(StopReason::Step);
}

StopEvent DebugSession::stepOver() {
  const auto& steps = recording().steps;
  if (atEnd()) return stopped(StopReason::End);
  const uint32_t depth = steps[step_].depth;
  for (uint32_t k = step_ + 1; k < steps.size(); ++k)
    if (steps[k].depth <= depth) return step_ = k, stopped(StopReason::Step);
  step_ = uint32_t(steps.size());
  return stopped(StopReason::End);
}

StopEvent DebugSession::stepOut() {
  const auto& steps = recording().steps;
  if (atEnd()) return stopped(StopReason::End);
  const uint32_t depth = steps[step_].depth;
  for (uint32_t k = step_ + 1; depth > 0 && k < steps.size(); ++k)
    if (steps[k].depth < depth) return step_ = k, stopped(StopReason::Step);
  step_ = uint32_t(steps.size());
  return stopped(StopReason::End);
}

StopEvent DebugSession::stepBack() {
  if (step_ == 0) return stopped(StopReason::Start);
  const uint32_t n = uint32_t(recording().steps.size());
  step_ = std::min(step_, n) - 1;
  return stopped(step_ == 0 ? StopReason::Start : StopReason::Step);
}

// The steps where a bound breakpoint is hit, with the breakpoints there, in run order.
std::map<uint32_t, std::vector<uint32_t>> DebugSession::breakpointSteps() const {
  std::map<uint32_t, std::vector<uint32_t>> out;
  const dbg::LaneRecording& r = recording();
  for (const Breakpoint& b : breakpoints_) {
    if (!b.bound) continue;
    for (uint32_t s : r.stepsAtLine(b.file, capture_->sourceMap.toCompiled(b.line))) out[s].push_back(b.id);
  }
  return out;
}

// Whether the breakpoints `ids` at `step` stop there: any unconditional one, or a condition
// that is true (or cannot be evaluated: that stops too, with the reason).
bool DebugSession::breakpointHit(uint32_t step, const std::vector<uint32_t>& ids, StopEvent& event) const {
  event = stopped(StopReason::Breakpoint);
  for (uint32_t id : ids) {
    const Breakpoint& b = *std::find_if(breakpoints_.begin(), breakpoints_.end(), [&](const Breakpoint& x) { return x.id == id; });
    if (b.condition.empty()) {
      event.breakpoints.push_back(id);
      continue;
    }
    dbg::Evaluation e = dbg::evaluateAt(b.condition, recording(), step, suggest);
    if (!e.ok) {
      event.breakpoints.push_back(id);
      event.conditionError = "breakpoint " + std::to_string(id) + ": condition '" + b.condition + "': " + e.error;
    } else if (e.value.type.isScalar() && e.value.words.size() == 1 && e.value.words[0] != 0) {
      event.breakpoints.push_back(id);
    }
  }
  return !event.breakpoints.empty();
}

StopEvent DebugSession::continueForward() {
  const auto hits = breakpointSteps();
  for (auto it = hits.upper_bound(step_); !atEnd() && it != hits.end(); ++it) {
    StopEvent e;
    if (breakpointHit(it->first, it->second, e)) return step_ = it->first, e;
  }
  step_ = uint32_t(recording().steps.size());
  return stopped(StopReason::End);
}

StopEvent DebugSession::reverseContinue() {
  const auto hits = breakpointSteps();
  auto it = hits.lower_bound(step_);
  while (it != hits.begin()) {
    --it;
    StopEvent e;
    if (breakpointHit(it->first, it->second, e)) return step_ = it->first, e;
  }
  step_ = 0;
  return stopped(StopReason::Start);
}

void DebugSession::restart() { step_ = 0; }

void DebugSession::goTo(uint32_t step) { step_ = std::min<uint32_t>(step, uint32_t(recording().steps.size())); }

// --- Breakpoints -----------------------------------------------------------------------------

Breakpoint DebugSession::addBreakpoint(std::string_view where, std::string condition) {
  Breakpoint b;
  b.id = nextBreakpointId_++;
  b.requested = std::string(where);
  b.condition = std::move(condition);
  const dbg::LaneRecording& r = recording();
  const size_t colon = where.rfind(':');
  uint32_t line = 0;
  int32_t file = int32_t(location().file);
  if (colon != std::string_view::npos) file = r.debugInfo().findFile(r.module(), where.substr(0, colon));
  if (!parseLine(colon == std::string_view::npos ? where : where.substr(colon + 1), line)) {
    b.message = "'" + b.requested + "' is not LINE or FILE:LINE";
  } else if (file < 0) {
    b.message = "no file '" + std::string(where.substr(0, colon)) + "' in this shader";
  } else {
    bindAt(b, uint32_t(file), line);
  }
  breakpoints_.push_back(b);
  return b;
}

// Binds `b` to the first line with code at or after student line `line` (as gdb does).
void DebugSession::bindAt(Breakpoint& b, uint32_t file, uint32_t line) {
  const dbg::LaneRecording& r = recording();
  const frontend::SourceMap& map = capture_->sourceMap;
  const uint32_t compiled = map.toCompiled(line);
  dbg::BreakpointBinding binding = compiled ? r.debugInfo().bindBreakpoint(file, compiled) : dbg::BreakpointBinding{};
  const uint32_t bound = binding.bound ? map.toStudent(binding.line) : 0;
  if (!bound) {
    b.message = "line " + std::to_string(line) + " has no code at or after it";
    return;
  }
  b.bound = true;
  b.file = binding.file;
  b.line = bound;
  if (bound != line) b.message = "moved from line " + std::to_string(line) + " to " + std::to_string(bound);
  b.hits = uint32_t(r.stepsAtLine(b.file, binding.line).size());
  if (!b.condition.empty()) {
    const std::vector<uint32_t> at = r.stepsAtLine(b.file, binding.line);
    dbg::Evaluation e = dbg::evaluateAt(b.condition, r, at.empty() ? 0 : at.front(), suggest);
    if (!e.ok && !at.empty()) b.message += (b.message.empty() ? "" : "; ") + ("condition: " + e.error);
  }
}

bool DebugSession::deleteBreakpoint(uint32_t id) {
  auto it = std::find_if(breakpoints_.begin(), breakpoints_.end(), [&](const Breakpoint& b) { return b.id == id; });
  if (it == breakpoints_.end()) return false;
  breakpoints_.erase(it);
  return true;
}

void DebugSession::deleteAllBreakpoints() { breakpoints_.clear(); }

}  // namespace pipette::debugger
