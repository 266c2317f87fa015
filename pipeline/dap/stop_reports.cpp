// The motions of a launched session and what they report (see debug_requests.hpp): each
// request is answered first, then the stop is an event — `stopped` with its reason (entry,
// step, breakpoint) or, past the last step, the run's outcome on the console and `exited`
// then `terminated`. The launch's findings (what was captured, the diagnoses) go to the
// debug console as `output` events.
#include <cstdio>

#include "interpreter/debug/glsl_value.hpp"
#include "pipeline/dap/debug_requests.hpp"

namespace pipette::dap {

namespace dbg = pipette::debugger;
using nlohmann::json;

namespace {

std::string formatVec4(const glm::vec4& v) {
  char text[128];
  std::snprintf(text, sizeof text, "(%g, %g, %g, %g)", v.x, v.y, v.z, v.w);
  return text;
}

// "the fragment shader of pixel (12, 7), gl_FragCoord = (12.5, 92.5, 0.5, 1)" and the like.
std::string describeCapture(const dbg::Capture& c) {
  if (c.stage == dbg::Stage::Vertex)
    return "Debugging the vertex shader of vertex " + std::to_string(c.vertex) + " of draw " + std::to_string(c.draw) + ".";
  std::string text = "Debugging the fragment shader at pixel (" + std::to_string(c.pixel.x) + ", " + std::to_string(c.pixel.y) +
                     ") of the " + std::to_string(c.width) + "x" + std::to_string(c.height) + " image (x from the left, y from the top); " +
                     "gl_FragCoord = " + formatVec4(c.fragCoord) + ".";
  if (c.fragments.size() > 1)
    text += "\n" + std::to_string(c.fragments.size()) + " fragments reached this pixel; this is fragment " +
            std::to_string(c.chosenFragment) + " (draw " + std::to_string(c.fragments[c.chosenFragment].draw) + ", primitive " +
            std::to_string(c.fragments[c.chosenFragment].primitive) + ").";
  return text;
}

std::string describeWritten(const dbg::Capture& c) {
  switch (c.written.kind) {
    case dbg::Written::Kind::Color: return "The renderer wrote " + formatVec4(c.written.color) + " to the pixel.";
    case dbg::Written::Kind::Discarded: return "The fragment was discarded: the renderer wrote nothing for it.";
    case dbg::Written::Kind::DepthFailed: return "The fragment failed the depth test: the renderer wrote nothing for it.";
    case dbg::Written::Kind::Vertex: return "The vertex's gl_Position is " + formatVec4(c.written.color) + ".";
  }
  return "";
}

const char* reasonOf(dbg::StopReason reason) {
  switch (reason) {
    case dbg::StopReason::Entry: return "entry";
    case dbg::StopReason::Breakpoint: return "breakpoint";
    default: return "step";
  }
}

}  // namespace

void DebugRequests::announce() {
  channel_.output(describeCapture(*capture_));
  channel_.output(describeWritten(*capture_));
  std::vector<std::string> diagnoses = session_.diagnoses();
  if (!diagnoses.empty()) {
    std::string text = "Diagnoses:\n";
    for (const std::string& d : diagnoses) text += "  " + d + "\n";
    channel_.output(text);
  }
}

void DebugRequests::start() {
  if (stopOnEntry_) {
    session_.restart();
    return report({dbg::StopReason::Entry, {}, {}});
  }
  report(session_.continueForward());
}

void DebugRequests::move(const std::string& command, const json& request, const json& arguments) {
  if (ended_) throw RequestError("the run has ended");
  uint32_t lane = arguments.contains("threadId") ? laneOfThread(arguments) : session_.lane();
  if (lane != session_.lane()) {
    // Stepping another lane's thread follows that lane from here on (the REPL's `lane N`).
    std::string error;
    if (!session_.selectLane(lane, &error)) throw RequestError(error);
  }
  channel_.respond(request, command == "continue" ? json{{"allThreadsContinued", true}} : json::object());
  if (command == "pause") return report({dbg::StopReason::Step, {}, {}});  // nothing runs: it is already paused
  if (command == "next") return report(session_.stepOver());
  if (command == "stepIn") return report(session_.stepIn());
  if (command == "stepOut") return report(session_.stepOut());
  if (command == "continue") return report(session_.continueForward());
  if (command == "stepBack") return report(session_.stepBack());
  report(session_.reverseContinue());
}

void DebugRequests::report(const dbg::StopEvent& stop) {
  handles_.clear();
  otherLanes_.clear();
  if (stop.reason == dbg::StopReason::End) return end();
  json body = {{"reason", reasonOf(stop.reason)}, {"threadId", session_.lane() + 1}, {"allThreadsStopped", true}};
  if (stop.reason == dbg::StopReason::Start) body["description"] = "at the first step of the run (nothing before it)";
  if (!stop.breakpoints.empty()) body["hitBreakpointIds"] = stop.breakpoints;
  if (!stop.conditionError.empty()) {
    body["text"] = stop.conditionError;
    channel_.output("A breakpoint condition could not be evaluated, so it stopped: " + stop.conditionError, "important");
  }
  channel_.event("stopped", body);
}

// The end of the run: how it ended, then the events that close the session. exited comes
// first: a client may disconnect as soon as it sees terminated.
void DebugRequests::end() {
  ended_ = true;
  channel_.output("The invocation " + session_.outcome() + ". " + describeWritten(*capture_));
  channel_.event("exited", {{"exitCode", 0}});
  channel_.event("terminated");
}

void DebugRequests::terminate() {
  if (!ended_) end();
}

}  // namespace pipette::dap
