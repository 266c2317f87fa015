// Responses, events and capabilities of the Debug Adapter Protocol (see protocol.hpp).
#include "pipeline/dap/protocol.hpp"

namespace pipette::dap {

void Channel::send(json message) {
  message["seq"] = seq_++;
  writer_.write(message);
}

// A request's seq and command, read defensively (the server answers even a request whose
// own fields are malformed, as well as it can).
static json requestSeq(const json& request) {
  auto it = request.find("seq");
  return it != request.end() && it->is_number_integer() ? *it : json(0);
}
static std::string requestCommand(const json& request) {
  auto it = request.find("command");
  return it != request.end() && it->is_string() ? it->get<std::string>() : std::string();
}

void Channel::respond(const json& request, json body) {
  send({{"type", "response"}, {"request_seq", requestSeq(request)}, {"success", true},
        {"command", requestCommand(request)}, {"body", std::move(body)}});
}

void Channel::fail(const json& request, const std::string& message) {
  // `message` is the short text; body.error is the Message object VS Code formats and shows.
  send({{"type", "response"},
        {"request_seq", requestSeq(request)},
        {"success", false},
        {"command", requestCommand(request)},
        {"message", message},
        {"body", {{"error", {{"id", 1}, {"format", message}, {"showUser", true}}}}}});
}

void Channel::event(const std::string& name, json body) {
  send({{"type", "event"}, {"event", name}, {"body", std::move(body)}});
}

void Channel::output(const std::string& text, const std::string& category) {
  event("output", {{"category", category}, {"output", text.empty() || text.back() == '\n' ? text : text + "\n"}});
}

json capabilities() {
  return {
      {"supportsConfigurationDoneRequest", true},
      {"supportsConditionalBreakpoints", true},
      {"supportsEvaluateForHovers", true},
      {"supportsStepBack", true},  // stepBack and reverseContinue: the run is recorded
      {"supportsTerminateRequest", true},
      {"supportsDelayedStackTraceLoading", false},
      {"supportsSetVariable", false},  // the record is of a run that has happened
      {"supportsRestartRequest", false},
      {"supportsFunctionBreakpoints", false},
      {"supportsHitConditionalBreakpoints", false},
      {"supportsLogPoints", false},
      {"supportsExceptionInfoRequest", false},
      {"exceptionBreakpointFilters", json::array()},
  };
}

const json& requireField(const json& object, const char* name, json::value_t type, const char* what) {
  if (!object.is_object()) throw RequestError(std::string("the request has no arguments object (it needs '") + name + "')");
  auto it = object.find(name);
  if (it == object.end()) throw RequestError(std::string("the request's arguments lack '") + name + "'");
  bool ok = it->type() == type || (type == json::value_t::number_integer && it->is_number_unsigned()) ||
            (type == json::value_t::number_float && it->is_number());
  if (!ok) throw RequestError(std::string("'") + name + "' must be " + what);
  return *it;
}

int64_t requireInteger(const json& object, const char* name) {
  const json& v = requireField(object, name, json::value_t::number_integer, "a whole number");
  if (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(INT64_MAX)) throw RequestError(std::string("'") + name + "' is out of range");
  return v.get<int64_t>();
}

}  // namespace pipette::dap
