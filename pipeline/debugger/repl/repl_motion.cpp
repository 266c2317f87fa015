// Moving through the recorded run (step, next, finish, continue, and backwards), and showing
// where each move stopped: the line with its source and a marker, a header naming the
// function when it changes, the breakpoint that stopped it, or how the invocation ended.
#include <algorithm>

#include "interpreter/debug/glsl_value.hpp"
#include "pipeline/debugger/repl/pixel_report.hpp"
#include "pipeline/debugger/repl/repl.hpp"

namespace pipette::debugger::repl {

namespace dbg = pipette::interp::debug;

namespace {

// reverse-next: back to the previous step at this call depth or shallower (over calls).
StopEvent reverseNext(DebugSession& s) {
  Location here = s.location();
  if (s.step() == 0) return {StopReason::Start, {}, {}};
  uint32_t depth = here.atEnd ? 0 : here.depth;
  uint32_t step = s.step();
  while (step > 0) {
    --step;
    if (s.locationOf(step).depth <= depth) break;
  }
  s.goTo(step);
  return {step == 0 ? StopReason::Start : StopReason::Step, {}, {}};
}

}  // namespace

void Repl::move(CommandId id) {
  if (session_.atEnd() && (id == CommandId::Step || id == CommandId::Next || id == CommandId::Finish ||
                           id == CommandId::Continue))
    return fail("the invocation has ended; 'back', 'reverse-continue' or 'run' go back into it");
  if (!session_.atEnd() && session_.step() == 0 &&
      (id == CommandId::Back || id == CommandId::ReverseNext || id == CommandId::ReverseContinue ||
       id == CommandId::ReverseFinish))
    return fail("already at the start of the shader; nothing ran before this line");
  StopEvent event;
  switch (id) {
    case CommandId::Step: event = session_.stepIn(); break;
    case CommandId::Next: event = session_.stepOver(); break;
    case CommandId::Finish: event = session_.stepOut(); break;
    case CommandId::Continue: event = session_.continueForward(); break;
    case CommandId::Back: event = session_.stepBack(); break;
    case CommandId::ReverseNext: event = reverseNext(session_); break;
    case CommandId::ReverseContinue: event = session_.reverseContinue(); break;
    case CommandId::ReverseFinish: {
      std::vector<FrameInfo> frames = session_.backtrace();
      if (frames.size() < 2) return fail("reverse-finish: " + frames.front().function + " has no caller; 'run' goes back to its start");
      session_.goTo(frames[1].step);
      event.reason = StopReason::Step;
      break;
    }
    default: return;
  }
  showStop(event);
}

void Repl::restart() {
  session_.restart();
  showLocation(true);
}

void Repl::showStop(const StopEvent& event) {
  if (!event.conditionError.empty()) out_ << "a breakpoint's condition could not be evaluated: " << event.conditionError << "\n";
  switch (event.reason) {
    case StopReason::Breakpoint: {
      out_ << (event.breakpoints.size() > 1 ? "Breakpoints " : "Breakpoint ");
      for (size_t i = 0; i < event.breakpoints.size(); ++i) out_ << (i ? ", " : "") << event.breakpoints[i];
      out_ << ", ";
      showLocation(true);
      return;
    }
    case StopReason::End: showEnd(); return;
    case StopReason::Start: out_ << "back at the start of the shader\n"; showLocation(true); return;
    case StopReason::Entry:
    case StopReason::Step: showLocation(false); return;
  }
}

void Repl::showLocation(bool withHeader) {
  Location at = session_.location();
  if (at.atEnd) return showEnd();
  if (withHeader || at.function != shownFunction_ || at.depth != shownDepth_)
    out_ << at.function << "() at " << at.path << ":" << at.line << "\n";
  shownFunction_ = at.function;
  shownDepth_ = at.depth;
  bool breakpoint = std::any_of(session_.breakpoints().begin(), session_.breakpoints().end(), [&](const Breakpoint& b) {
    return b.bound && b.file == at.file && b.line == at.line;
  });
  uint32_t fileLines = uint32_t(session_.sourceLines(at.file).size());
  int width = int(std::to_string(std::max(fileLines, at.line)).size());
  std::string shown = formatSourceLine(at.line, at.text, true, breakpoint, width);
  shown.pop_back();  // the newline, so that a note can follow on the same line
  out_ << shown;
  const dbg::Step& step = session_.recording().steps[at.step];
  if (at.kind == dbg::StepKind::Return) {
    if (std::optional<dbg::Value> value = session_.recording().returnValue(step))
      out_ << "    <- returns " << dbg::formatValue(*value);
    else
      out_ << "    <- returns";
  } else if (at.kind == dbg::StepKind::Discard) {
    out_ << "    <- discard: the fragment is dropped here";
  } else if (at.kind == dbg::StepKind::Demote) {
    out_ << "    <- demoted to a helper: its outputs no longer count";
  }
  out_ << "\n";
}

void Repl::showEnd() {
  const Capture& c = session_.capture();
  out_ << "the invocation has ended (" << session_.outcome() << ")";
  switch (c.written.kind) {
    case Written::Kind::Color:
      out_ << "; the renderer wrote " << formatColor(c.written.color) << "\n";
      break;
    case Written::Kind::Discarded: out_ << "; it was discarded, so nothing was written to the pixel\n"; break;
    case Written::Kind::DepthFailed:
      out_ << "; it failed the depth test, so its colour was dropped\n";
      break;
    case Written::Kind::Vertex: out_ << "; the renderer stored gl_Position = " << formatVec4(c.written.color) << "\n"; break;
  }
  shownFunction_.clear();
}

}  // namespace pipette::debugger::repl
