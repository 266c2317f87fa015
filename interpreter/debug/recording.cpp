// Look-ups in a Recording: a variable's value at any step (its words when the run began, with
// the recorded changes applied up to then), its history, the names in scope, the backtrace,
// breakpoint hits and line counts, and where the quad's other lanes were.
#include "interpreter/debug/recording.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <map>

namespace pipette::interp::debug {

namespace {
constexpr uint64_t kEnd = std::numeric_limits<uint64_t>::max();
}

std::vector<uint32_t> LaneRecording::storageWords(uint32_t storage, uint64_t time) const {
  const Variable& v = debugInfo().variables[storage];
  if (storage >= initialOffset_.size() || initialOffset_[storage] == ~0u) return {};
  std::vector<uint32_t> out(initial_.begin() + initialOffset_[storage],
                            initial_.begin() + initialOffset_[storage] + v.type.words);
  for (uint32_t index : changesOf_[storage]) {
    const Change& c = changes[index];
    if (c.time >= time) break;
    std::copy_n(words.begin() + c.after, c.words, out.begin() + c.offset);
  }
  return out;
}

const CallFrame::Alias* LaneRecording::aliasOf(uint32_t variable, uint32_t frame) const {
  const Variable& v = debugInfo().variables[variable];
  for (; frame < frames.size(); frame = frames[frame].parent) {
    if (int32_t(frames[frame].function) != v.function) continue;
    for (const CallFrame::Alias& a : frames[frame].aliases)
      if (a.parameter == variable) return &a;
    return nullptr;
  }
  return nullptr;
}

std::optional<Value> LaneRecording::viewAt(uint32_t variable, uint32_t frame, uint64_t time) const {
  const Variable& v = debugInfo().variables[variable];
  if (v.home == Variable::Home::Register) return Value{v.type, storageWords(variable, time)};
  const CallFrame::Alias* a = aliasOf(variable, frame);
  if (!a) return std::nullopt;
  std::vector<uint32_t> all = storageWords(a->storage, time);
  if (a->offset + v.type.words > all.size()) return std::nullopt;
  return Value{v.type, std::vector<uint32_t>(all.begin() + a->offset, all.begin() + a->offset + v.type.words)};
}

std::optional<Value> LaneRecording::valueAt(uint32_t variable, uint32_t step) const {
  if (step >= steps.size()) return std::nullopt;
  return viewAt(variable, steps[step].frame, steps[step].time);
}

std::optional<Value> LaneRecording::valueAfter(uint32_t variable, uint32_t step) const {
  if (step >= steps.size()) return std::nullopt;
  return viewAt(variable, steps[step].frame, step + 1 < steps.size() ? steps[step + 1].time : kEnd);
}

std::optional<Value> LaneRecording::valueAtTime(uint32_t variable, uint64_t time) const {
  const uint32_t step = stepAtTime(time);
  return viewAt(variable, step < steps.size() ? steps[step].frame : 0, time);
}

Value LaneRecording::finalValue(uint32_t variable) const {
  const Variable& v = debugInfo().variables[variable];
  if (v.home == Variable::Home::Register && !final_.empty())
    return Value{v.type, std::vector<uint32_t>(final_.begin() + initialOffset_[variable],
                                               final_.begin() + initialOffset_[variable] + v.type.words)};
  std::optional<Value> last = viewAt(variable, steps.empty() ? 0 : steps.back().frame, kEnd);
  return last ? *last : Value{v.type, std::vector<uint32_t>(v.type.words, 0)};
}

Value LaneRecording::changeBefore(const Change& c) const {
  return Value{*c.type, std::vector<uint32_t>(words.begin() + c.before, words.begin() + c.before + c.words)};
}

Value LaneRecording::changeAfter(const Change& c) const {
  return Value{*c.type, std::vector<uint32_t>(words.begin() + c.after, words.begin() + c.after + c.words)};
}

std::optional<Value> LaneRecording::returnValue(const Step& s) const {
  if (s.returnValue == ~0u) return std::nullopt;
  const GlslType& type = debugInfo().functions[s.function].returnType;
  return Value{type, std::vector<uint32_t>(words.begin() + s.returnValue, words.begin() + s.returnValue + type.words)};
}

std::vector<HistoryEntry> LaneRecording::history(uint32_t variable) const {
  std::vector<HistoryEntry> out;
  const Variable& v = debugInfo().variables[variable];
  // The changes of `storage` in [from, to) that touch words [base, base + v's size), each with
  // the value after it (applied one by one, so a long loop's history costs one pass).
  auto collect = [&](uint32_t storage, uint32_t base, uint64_t from, uint64_t to) {
    std::vector<uint32_t> all = storageWords(storage, 0);
    for (uint32_t index : changesOf_[storage]) {
      const Change& c = changes[index];
      std::copy_n(words.begin() + c.after, c.words, all.begin() + c.offset);
      if (c.time < from || c.time >= to || c.offset + c.words <= base || c.offset >= base + v.type.words) continue;
      out.push_back({stepAtTime(c.time), index,
                     Value{v.type, std::vector<uint32_t>(all.begin() + base, all.begin() + base + v.type.words)}});
    }
  };
  if (v.home == Variable::Home::Register) {
    collect(variable, 0, 0, kEnd);
    return out;
  }
  // A pointer parameter takes the values of what it points to, during each call.
  for (uint32_t f = 0; f < frames.size(); ++f) {
    if (int32_t(frames[f].function) != v.function) continue;
    const CallFrame::Alias* a = aliasOf(variable, f);
    if (!a) continue;
    const uint32_t exit = frames[f].exitStep;
    collect(a->storage, a->offset, steps[frames[f].entryStep].time,
            exit + 1 < steps.size() ? steps[exit + 1].time : kEnd);
  }
  return out;
}

// Locals and parameters of the step's function whose scope holds the step's block, and the
// globals. Where names repeat, the innermost scope wins; between equal scopes (two `for`
// loops' `i`), the one declared last at or before the step's line.
std::vector<ScopedVariable> LaneRecording::variablesInScope(uint32_t step) const {
  std::vector<ScopedVariable> out;
  if (step >= steps.size()) return out;
  const Step& s = steps[step];
  const DebugInfo& info = debugInfo();
  const Module& m = module();
  const uint32_t line = s.line < m.lines.size() ? m.lines[s.line].line : 0;
  auto rank = [&](const Variable& v) {
    const uint32_t width = v.function < 0 ? ~0u : v.scopeEnd - v.scopeBegin;
    const uint32_t declared = v.declarationLine < m.lines.size() ? m.lines[v.declarationLine].line : 0;
    return std::make_pair(~width, declared <= line ? declared : 0);  // larger is preferred
  };
  std::map<std::string, size_t> best;  // name -> index in out of the one the name means
  for (uint32_t i = 0; i < info.variables.size(); ++i) {
    const Variable& v = info.variables[i];
    if (v.temporary || v.name.empty() || !info.inScope(v, s.function, s.block)) continue;
    out.push_back({i, false});
    auto [it, inserted] = best.emplace(v.name, out.size() - 1);
    if (inserted) continue;
    if (rank(v) > rank(info.variables[out[it->second].variable])) {
      out[it->second].shadowed = true;
      it->second = out.size() - 1;
    } else {
      out.back().shadowed = true;
    }
  }
  return out;
}

int32_t LaneRecording::resolveName(std::string_view name, uint32_t step) const {
  uint32_t line = 0;
  const size_t at = name.find('@');
  if (at != std::string_view::npos) {
    std::from_chars(name.data() + at + 1, name.data() + name.size(), line);
    name = name.substr(0, at);
  }
  const DebugInfo& info = debugInfo();
  for (const ScopedVariable& sv : variablesInScope(step)) {
    const Variable& v = info.variables[sv.variable];
    if (v.name != name) continue;
    if (line ? module().lines[v.declarationLine].line == line : !sv.shadowed) return int32_t(sv.variable);
  }
  return -1;
}

std::vector<FrameView> LaneRecording::backtrace(uint32_t step) const {
  std::vector<FrameView> out;
  if (step >= steps.size()) return out;
  uint32_t line = steps[step].line;
  for (uint32_t f = steps[step].frame; f < frames.size(); f = frames[f].parent) {
    out.push_back({f, frames[f].function, line, frames[f].depth});
    if (frames[f].callStep < steps.size()) line = steps[frames[f].callStep].line;
  }
  return out;
}

std::vector<uint32_t> LaneRecording::stepsAtLine(uint32_t file, uint32_t line) const {
  std::vector<uint32_t> out;
  const Module& m = module();
  for (uint32_t i = 0; i < steps.size(); ++i) {
    const SourceLine& l = m.lines[steps[i].line];
    if (steps[i].kind == StepKind::Statement && steps[i].line && l.fileIndex == file && l.line == line)
      out.push_back(i);
  }
  return out;
}

std::vector<LineCount> LaneRecording::lineCounts() const {
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> counts;
  for (const Step& s : steps)
    if (s.kind == StepKind::Statement && s.line)
      ++counts[{module().lines[s.line].fileIndex, module().lines[s.line].line}];
  std::vector<LineCount> out;
  for (const auto& [key, count] : counts) out.push_back({key.first, key.second, count});
  return out;
}

uint32_t LaneRecording::stepAtTime(uint64_t time) const {
  auto it = std::upper_bound(steps.begin(), steps.end(), time,
                             [](uint64_t t, const Step& s) { return t < s.time; });
  return it == steps.begin() ? uint32_t(steps.size()) : uint32_t(it - steps.begin() - 1);
}

std::vector<QuadLane> Recording::quadAt(uint32_t step) const {
  std::vector<QuadLane> out;
  if (step >= lane().steps.size()) return out;
  const Step& s = lane().steps[step];
  for (uint32_t i = 0; i < lanes.size(); ++i) {
    const LaneRecording& l = lanes[i];
    QuadLane q{i, l.lane, l.helper, l.stepAtTime(s.time), ((s.lanesTogether >> i) & 1u) != 0, false};
    for (const Step& other : l.steps)
      if (other.kind == StepKind::Discard && other.time <= s.time) q.discarded = true;
    out.push_back(q);
  }
  return out;
}

}  // namespace pipette::interp::debug
