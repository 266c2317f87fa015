// The DAP server's message loop and the session's life cycle (see server.hpp): initialize,
// launch (the initialized event follows a launch that succeeded, so that breakpoints bind to
// the compiled shaders), configurationDone (which starts the run: stop on entry or at the
// first breakpoint), then the debugging requests, then disconnect.
#include "pipeline/dap/server.hpp"

#include <ostream>

#include "frontend/diagnostic.hpp"

#include "pipeline/dap/debug_requests.hpp"
#include "pipeline/dap/launch_arguments.hpp"

namespace pipette::dap {

Server::Server(std::istream& in, std::ostream& out, std::ostream& log, Launcher launcher)
    : reader_(in), writer_(out), channel_(writer_), log_(log), launcher_(std::move(launcher)) {}

Server::~Server() = default;

int Server::run() {
  while (!done_) {
    Frame frame = reader_.next();
    if (std::holds_alternative<EndOfInput>(frame)) break;
    if (auto* e = std::get_if<FrameError>(&frame)) {
      log_ << "pipette dap: a malformed message was skipped: " << e->message << std::endl;
      continue;
    }
    dispatch(std::get<nlohmann::json>(frame));
  }
  return 0;
}

void Server::dispatch(const nlohmann::json& message) {
  auto type = message.find("type");
  auto command = message.find("command");
  if (type == message.end() || *type != "request") {
    // Responses to reverse requests we never send, or events: nothing to answer.
    log_ << "pipette dap: ignored a message that is not a request" << std::endl;
    return;
  }
  if (command == message.end() || !command->is_string()) {
    channel_.fail(message, "the request has no 'command'");
    return;
  }
  auto arguments = message.find("arguments");
  const nlohmann::json none = nlohmann::json::object();
  try {
    handle(command->get<std::string>(), message, arguments == message.end() ? none : *arguments);
  } catch (const RequestError& e) {
    channel_.fail(message, e.what());
  } catch (const std::exception& e) {
    // A Pipette bug, not the student's: answer, log, and stay up.
    log_ << "pipette dap: internal error in '" << command->get<std::string>() << "': " << e.what() << std::endl;
    channel_.fail(message, std::string("internal error in pipette dap: ") + e.what());
  }
}

void Server::handle(const std::string& command, const nlohmann::json& request, const nlohmann::json& arguments) {
  if (command == "initialize") return initialize(request);
  if (!initialized_ && command != "disconnect") throw RequestError("send 'initialize' before '" + command + "'");
  if (command == "launch") return launch(request, arguments);
  if (command == "attach") throw RequestError("pipette dap only launches: use \"request\": \"launch\"");
  if (command == "configurationDone") return configurationDone(request);
  if (command == "disconnect" || command == "terminate") {
    channel_.respond(request);
    if (command == "terminate" && session_ && !session_->ended()) session_->terminate();
    if (command == "disconnect") done_ = true;
    return;
  }
  if (command == "setBreakpoints" && !session_) {
    // Before a successful launch there is no shader to bind to (VS Code waits for the
    // initialized event, which only a successful launch sends; other clients may not).
    nlohmann::json breakpoints = nlohmann::json::array();
    if (arguments.is_object() && arguments.contains("breakpoints") && arguments["breakpoints"].is_array())
      for (size_t i = 0; i < arguments["breakpoints"].size(); ++i)
        breakpoints.push_back({{"verified", false}, {"message", "the shaders are not loaded yet (launch first)"}});
    return channel_.respond(request, {{"breakpoints", breakpoints}});
  }
  if (command == "setExceptionBreakpoints") return channel_.respond(request, {{"breakpoints", nlohmann::json::array()}});
  if (command == "threads" && !session_) return channel_.respond(request, {{"threads", nlohmann::json::array()}});
  session(command).handle(command, request, arguments);
}

void Server::initialize(const nlohmann::json& request) {
  if (initialized_) throw RequestError("'initialize' was already sent");
  initialized_ = true;
  channel_.respond(request, capabilities());
}

void Server::launch(const nlohmann::json& request, const nlohmann::json& arguments) {
  if (session_) throw RequestError("a session is already launched; one `pipette dap` debugs one invocation");
  LaunchArguments launch = parseLaunchArguments(arguments);
  for (const std::string& w : launch.warnings) channel_.output(w, "important");
  debugger::CaptureResult captured = launcher_(launch);
  if (!captured.ok()) {
    // The student's mistake, with file:line:col, as the launch's error (VS Code shows it).
    std::string message = frontend::formatDiagnostics(captured.diagnostics) + captured.error;
    while (!message.empty() && message.back() == '\n') message.pop_back();
    throw RequestError(message.empty() ? "the launch failed" : message);
  }
  if (!captured.diagnostics.empty()) channel_.output(frontend::formatDiagnostics(captured.diagnostics));  // warnings
  session_ = std::make_unique<DebugRequests>(channel_, captured.capture, launch.stopOnEntry);
  channel_.respond(request);
  channel_.event("initialized");
  session_->announce();
}

void Server::configurationDone(const nlohmann::json& request) {
  channel_.respond(request);
  if (configured_ || !session_) return;
  configured_ = true;
  session_->start();
}

DebugRequests& Server::session(const std::string& command) {
  if (!session_) throw RequestError("'" + command + "' needs a launched session; send 'launch' first");
  return *session_;
}

}  // namespace pipette::dap
