// `pipette dap`: a Debug Adapter Protocol server on a pair of streams (standard input and
// output). It reads framed requests one at a time and answers each; a session never blocks
// inside the executor (the run is recorded at launch, then browsed), so one thread suffices.
// Nothing the client sends can crash or wedge it: a bad frame is logged to `log` (stderr) and
// skipped, a bad request gets an error response, and the end of input ends the server.
#pragma once
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/dap/framing.hpp"
#include "pipeline/dap/launch_arguments.hpp"
#include "pipeline/dap/protocol.hpp"
#include "pipeline/debugger/debug_target.hpp"

namespace pipette::dap {

class DebugRequests;  // debug_requests.hpp: the requests on a launched session

// Renders what the launch arguments name and captures the chosen invocation. The command line
// supplies it (pipeline/cli/dap_command.cpp builds the scene as `pipette render` does); it
// throws RequestError for arguments that do not go together.
using Launcher = std::function<debugger::CaptureResult(const LaunchArguments&)>;

class Server {
 public:
  Server(std::istream& in, std::ostream& out, std::ostream& log, Launcher launcher);
  ~Server();
  // Serves until `disconnect` or the end of input (the client left); the exit status, 0.
  int run();

 private:
  void dispatch(const nlohmann::json& request);
  void handle(const std::string& command, const nlohmann::json& request, const nlohmann::json& arguments);
  void initialize(const nlohmann::json& request);
  void launch(const nlohmann::json& request, const nlohmann::json& arguments);
  void configurationDone(const nlohmann::json& request);
  DebugRequests& session(const std::string& command);

  MessageReader reader_;
  MessageWriter writer_;
  Channel channel_;
  std::ostream& log_;
  Launcher launcher_;
  bool initialized_ = false, configured_ = false, done_ = false;
  std::unique_ptr<DebugRequests> session_;
};

}  // namespace pipette::dap
