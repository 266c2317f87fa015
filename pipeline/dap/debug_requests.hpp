// The requests on a launched session: threads (one per lane of the 2x2 quad), stackTrace,
// scopes (locals, inputs, uniforms, outputs), variables (structured children), evaluate
// (watch, hover, repl), setBreakpoints (with conditions), and the motions — next, stepIn,
// stepOut, continue, stepBack, reverseContinue — each answered and then reported as a stopped
// event, or at the end of the run as exited then terminated. All of it is the DebugSession's
// cursor over the recorded run (pipeline/debugger/debug_session.hpp), shared with the REPL.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/dap/protocol.hpp"
#include "pipeline/dap/variable_handles.hpp"
#include "pipeline/debugger/debug_session.hpp"

namespace pipette::dap {

class DebugRequests {
 public:
  DebugRequests(Channel& channel, std::shared_ptr<const debugger::Capture> capture, bool stopOnEntry);

  // What was captured and the diagnoses, on the debug console (after the launch response).
  void announce();
  // configurationDone: stop on entry, or run to the first breakpoint (or the end).
  void start();
  void terminate();
  bool ended() const { return ended_; }
  // Every other request; throws RequestError for what it cannot do.
  void handle(const std::string& command, const nlohmann::json& request, const nlohmann::json& arguments);

 private:
  void threads(const nlohmann::json& request);
  void stackTrace(const nlohmann::json& request, const nlohmann::json& arguments);
  void scopes(const nlohmann::json& request, const nlohmann::json& arguments);
  void variables(const nlohmann::json& request, const nlohmann::json& arguments);
  void evaluate(const nlohmann::json& request, const nlohmann::json& arguments);
  void setBreakpoints(const nlohmann::json& request, const nlohmann::json& arguments);
  void move(const std::string& command, const nlohmann::json& request, const nlohmann::json& arguments);
  void report(const debugger::StopEvent& stop);
  void end();

  // The session as lane `lane` sees it now (the session itself for the lane it follows).
  const debugger::DebugSession& viewOf(uint32_t lane);
  uint32_t laneOfThread(const nlohmann::json& arguments, const char* field = "threadId") const;
  std::string threadName(const debugger::QuadLaneInfo& lane) const;
  std::string absolutePath(const std::string& path) const;

  Channel& channel_;
  std::shared_ptr<const debugger::Capture> capture_;
  debugger::DebugSession session_;
  bool stopOnEntry_ = false, ended_ = false;
  VariableHandles handles_;
  std::map<uint32_t, debugger::DebugSession> otherLanes_;  // views of the other lanes, until the next motion
  std::map<std::string, std::vector<uint32_t>> breakpointsOfSource_;  // absolute path -> session ids
};

// A DAP stack frame id for (lane, backtrace level), and back.
int64_t frameIdOf(uint32_t lane, uint32_t level);
bool splitFrameId(int64_t id, uint32_t& lane, uint32_t& level);

}  // namespace pipette::dap
