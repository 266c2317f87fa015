// The protocol objects of the Debug Adapter Protocol that the server sends: responses (success
// with a body, or failure with a message the editor shows), events, and the capabilities the
// server declares at `initialize`. Every outgoing message gets the next `seq`.
#pragma once
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/dap/framing.hpp"

namespace pipette::dap {

using nlohmann::json;

// A request the server cannot carry out: the handler throws it and the client gets an error
// response whose message is what() (VS Code shows it to the user as it stands).
class RequestError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Channel {
 public:
  explicit Channel(MessageWriter& writer) : writer_(writer) {}
  void respond(const json& request, json body = json::object());
  void fail(const json& request, const std::string& message);
  void event(const std::string& name, json body = json::object());
  // An `output` event: category "console" (the debug console), "stderr" or "important".
  void output(const std::string& text, const std::string& category = "console");

 private:
  void send(json message);
  MessageWriter& writer_;
  int seq_ = 1;
};

// What `initialize` answers: only what the server really does.
json capabilities();

// Field access for request arguments that never throws a JSON exception: a missing or
// mistyped field is a RequestError naming it.
const json& requireField(const json& object, const char* name, json::value_t type, const char* what);
int64_t requireInteger(const json& object, const char* name);

}  // namespace pipette::dap
