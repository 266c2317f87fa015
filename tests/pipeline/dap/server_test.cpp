// The DAP server on in-memory streams, with a launcher that fails as a shader with a compile
// error does: the life-cycle rules, the answers to malformed or out-of-order requests, and
// that malformed frames are logged and skipped rather than fatal. (tests/dap drives a real
// session with Microsoft's DAP client.)
#include "pipeline/dap/server.hpp"

#include <sstream>

#include <gtest/gtest.h>

namespace pipette::dap {
namespace {

using nlohmann::json;

std::string frame(const json& message) {
  std::string body = message.dump();
  return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
}

json request(int seq, const std::string& command, json arguments = json::object()) {
  return {{"seq", seq}, {"type", "request"}, {"command", command}, {"arguments", arguments}};
}

// Everything the server wrote, parsed back into messages.
std::vector<json> messagesIn(const std::string& out) {
  std::istringstream in(out);
  MessageReader reader(in);
  std::vector<json> messages;
  for (Frame f = reader.next(); std::holds_alternative<json>(f); f = reader.next()) messages.push_back(std::get<json>(f));
  return messages;
}

struct ServerRun {
  std::vector<json> messages;
  std::string log;
  int launches = 0;
  const json* responseTo(int seq) const {
    for (const json& m : messages)
      if (m["type"] == "response" && m["request_seq"] == seq) return &m;
    return nullptr;
  }
};

ServerRun serve(const std::string& input) {
  ServerRun run;
  std::istringstream in(input);
  std::ostringstream out, log;
  Server server(in, out, log, [&run](const LaunchArguments& a) {
    ++run.launches;
    debugger::CaptureResult failed;
    failed.diagnostics.push_back({frontend::Severity::Error, a.fragmentShader, 3, 5, "'nope': undeclared identifier", ""});
    return failed;
  });
  EXPECT_EQ(server.run(), 0);
  run.messages = messagesIn(out.str());
  run.log = log.str();
  return run;
}

TEST(DapServer, InitializeDeclaresWhatItDoes) {
  ServerRun r = serve(frame(request(1, "initialize", {{"adapterID", "pipette"}})));
  const json* answer = r.responseTo(1);
  ASSERT_TRUE(answer);
  EXPECT_EQ((*answer)["success"], true);
  EXPECT_EQ((*answer)["body"]["supportsConfigurationDoneRequest"], true);
  EXPECT_EQ((*answer)["body"]["supportsConditionalBreakpoints"], true);
  EXPECT_EQ((*answer)["body"]["supportsStepBack"], true);
  EXPECT_EQ((*answer)["body"]["supportsEvaluateForHovers"], true);
  EXPECT_EQ((*answer)["body"]["supportsSetVariable"], false);
}

TEST(DapServer, RequestsOutOfOrderAreRefusedWithAReason) {
  ServerRun r = serve(frame(request(1, "threads")) + frame(request(2, "initialize")) + frame(request(3, "stackTrace", {{"threadId", 1}})) +
                frame(request(4, "initialize")) + frame(request(5, "threads")) + frame(request(6, "frobnicate")));
  ASSERT_EQ(r.messages.size(), 6u);
  EXPECT_NE(r.responseTo(1)->value("message", "").find("send 'initialize' before 'threads'"), std::string::npos);
  EXPECT_EQ((*r.responseTo(2))["success"], true);
  EXPECT_NE(r.responseTo(3)->value("message", "").find("needs a launched session"), std::string::npos);
  EXPECT_NE(r.responseTo(4)->value("message", "").find("already"), std::string::npos);
  EXPECT_EQ((*r.responseTo(5))["body"]["threads"], json::array());
  EXPECT_EQ((*r.responseTo(6))["success"], false);
}

TEST(DapServer, CompileErrorIsTheLaunchErrorWithFileLineColumn) {
  ServerRun r = serve(frame(request(1, "initialize")) + frame(request(2, "launch", {{"fragmentShader", "/s/t.frag"}, {"pixel", {1, 2}}})));
  EXPECT_EQ(r.launches, 1);
  const json* answer = r.responseTo(2);
  ASSERT_TRUE(answer);
  EXPECT_EQ((*answer)["success"], false);
  EXPECT_NE((*answer)["message"].get<std::string>().find("/s/t.frag:3:5: error: 'nope': undeclared identifier"), std::string::npos)
      << (*answer)["message"];
  EXPECT_EQ((*answer)["body"]["error"]["showUser"], true);
  for (const json& m : r.messages) EXPECT_NE(m.value("event", ""), "initialized");  // only a launch that worked
}

TEST(DapServer, BadLaunchArgumentsNeverReachTheLauncher) {
  ServerRun r = serve(frame(request(1, "initialize")) + frame(request(2, "launch", {{"fragmentShader", "/s/t.frag"}, {"size", "big"}})) +
                frame(request(3, "setBreakpoints", {{"source", {{"path", "/s/t.frag"}}}, {"breakpoints", {{{"line", 4}}}}})));
  EXPECT_EQ(r.launches, 0);
  EXPECT_NE(r.responseTo(2)->value("message", "").find("'size'"), std::string::npos);
  const json& breakpoints = (*r.responseTo(3))["body"]["breakpoints"];
  ASSERT_EQ(breakpoints.size(), 1u);
  EXPECT_EQ(breakpoints[0]["verified"], false);
}

TEST(DapServer, MalformedInputIsLoggedAndSkipped) {
  std::string garbage = "Content-Length: 5\r\n\r\n{oops" + std::string("Content-Length: x\r\n\r\n") +
                        frame({{"type", "event"}, {"event", "x"}}) + frame({{"seq", 7}, {"type", "request"}, {"command", 5}});
  ServerRun r = serve(garbage + frame(request(8, "initialize")));
  EXPECT_NE(r.log.find("not valid JSON"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("not a whole number"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("not a request"), std::string::npos) << r.log;
  ASSERT_TRUE(r.responseTo(7));
  EXPECT_EQ((*r.responseTo(7))["success"], false);
  ASSERT_TRUE(r.responseTo(8));
  EXPECT_EQ((*r.responseTo(8))["success"], true);
}

TEST(DapServer, DisconnectEndsTheServer) {
  ServerRun r = serve(frame(request(1, "initialize")) + frame(request(2, "disconnect")) + frame(request(3, "threads")));
  EXPECT_TRUE(r.responseTo(2));
  EXPECT_FALSE(r.responseTo(3));  // nothing is read after disconnect
}

}  // namespace
}  // namespace pipette::dap
