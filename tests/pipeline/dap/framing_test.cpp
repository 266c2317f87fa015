// Content-Length framing: whole messages read back, and every malformed frame reported and
// skipped so that the next good one is still read.
#include "pipeline/dap/framing.hpp"

#include <sstream>

#include <gtest/gtest.h>

namespace pipette::dap {
namespace {

std::string frame(const std::string& body) { return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body; }

TEST(Framing, ReadsConsecutiveMessages) {
  std::istringstream in(frame(R"({"seq":1,"type":"request","command":"initialize"})") + frame(R"({"seq":2})"));
  MessageReader reader(in);
  Frame a = reader.next(), b = reader.next(), c = reader.next();
  ASSERT_TRUE(std::holds_alternative<nlohmann::json>(a));
  EXPECT_EQ(std::get<nlohmann::json>(a)["command"], "initialize");
  ASSERT_TRUE(std::holds_alternative<nlohmann::json>(b));
  EXPECT_EQ(std::get<nlohmann::json>(b)["seq"], 2);
  EXPECT_TRUE(std::holds_alternative<EndOfInput>(c));
}

TEST(Framing, AcceptsOtherHeadersAndAnyCase) {
  std::istringstream in("Content-Type: application/vscode-jsonrpc; charset=utf-8\r\ncontent-length:  2\r\n\r\n{}");
  MessageReader reader(in);
  EXPECT_TRUE(std::holds_alternative<nlohmann::json>(reader.next()));
}

TEST(Framing, MalformedFramesAreSkipped) {
  std::string good = frame(R"({"seq":9})");
  std::istringstream in("Content-Type: x\r\n\r\n" + good +                      // no length
                        "Content-Length: twelve\r\n\r\n" + good +               // not a number
                        frame("{not json") + frame("[1,2]") +                   // bad bodies
                        "Content-Length: 999999999999\r\n\r\n");                // absurd, then the end
  MessageReader reader(in);
  std::vector<std::string> kinds;
  for (;;) {
    Frame f = reader.next();
    if (std::holds_alternative<EndOfInput>(f)) break;
    if (auto* e = std::get_if<FrameError>(&f)) kinds.push_back("error: " + e->message);
    else kinds.push_back("message " + std::get<nlohmann::json>(f)["seq"].dump());
    ASSERT_LT(kinds.size(), 20u);
  }
  ASSERT_EQ(kinds.size(), 6u);
  EXPECT_NE(kinds[0].find("without Content-Length"), std::string::npos) << kinds[0];
  EXPECT_EQ(kinds[1], "message 9");
  EXPECT_NE(kinds[2].find("not a whole number"), std::string::npos) << kinds[2];
  EXPECT_EQ(kinds[3], "message 9");
  EXPECT_NE(kinds[4].find("not valid JSON"), std::string::npos) << kinds[4];
  EXPECT_NE(kinds[5].find("not an object"), std::string::npos) << kinds[5];
}

TEST(Framing, BodyCutShortIsTheEndOfInput) {
  std::istringstream in("Content-Length: 50\r\n\r\n{\"seq\":1}");
  MessageReader reader(in);
  EXPECT_TRUE(std::holds_alternative<EndOfInput>(reader.next()));
}

TEST(Framing, OversizedBodyIsSkippedAndReadingGoesOn) {
  std::string big(MessageReader::kMaxBody + 10, ' ');
  std::istringstream in(frame(big) + frame(R"({"seq":3})"));
  MessageReader reader(in);
  Frame first = reader.next();
  ASSERT_TRUE(std::holds_alternative<FrameError>(first));
  EXPECT_NE(std::get<FrameError>(first).message.find("larger than"), std::string::npos);
  Frame second = reader.next();
  ASSERT_TRUE(std::holds_alternative<nlohmann::json>(second));
  EXPECT_EQ(std::get<nlohmann::json>(second)["seq"], 3);
}

TEST(Framing, WriterFramesWithTheBodyLength) {
  std::ostringstream out;
  MessageWriter writer(out);
  writer.write({{"seq", 1}, {"text", "é"}});
  std::string s = out.str();
  size_t split = s.find("\r\n\r\n");
  ASSERT_NE(split, std::string::npos);
  std::string body = s.substr(split + 4);
  EXPECT_EQ(s.substr(0, split), "Content-Length: " + std::to_string(body.size()));
  EXPECT_EQ(nlohmann::json::parse(body)["text"], "é");
}

}  // namespace
}  // namespace pipette::dap
