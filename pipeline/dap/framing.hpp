// The Debug Adapter Protocol's base protocol: each message is a header block ("Content-Length:
// N", other headers ignored, each line ending in \r\n, an empty line after the last) followed by
// N bytes of UTF-8 JSON. The reader never trusts the client: a bad header, an absurd length or a
// body that is not a JSON object is reported as a FrameError and reading goes on at the next
// header block, so malformed input can neither crash nor wedge the server.
#pragma once
#include <cstddef>
#include <istream>
#include <mutex>
#include <ostream>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

namespace pipette::dap {

// What went wrong with one frame; the reader has skipped past it.
struct FrameError {
  std::string message;  // e.g. "header without Content-Length", "body is not JSON: ..."
};
struct EndOfInput {};  // the client closed the stream (between frames, or inside one)

using Frame = std::variant<nlohmann::json, FrameError, EndOfInput>;

class MessageReader {
 public:
  // A larger body is refused (and skipped): no DAP request comes near it.
  static constexpr size_t kMaxBody = 16u << 20;
  static constexpr size_t kMaxHeaderLine = 4096;

  explicit MessageReader(std::istream& in) : in_(in) {}
  // The next message: a JSON object, or why the frame was not one.
  Frame next();

 private:
  std::istream& in_;
};

// Writes whole frames; one lock so that no two messages interleave.
class MessageWriter {
 public:
  explicit MessageWriter(std::ostream& out) : out_(out) {}
  void write(const nlohmann::json& message);

 private:
  std::ostream& out_;
  std::mutex mutex_;
};

}  // namespace pipette::dap
