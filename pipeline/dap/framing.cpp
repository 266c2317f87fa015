// Content-Length framing of DAP messages (see framing.hpp): header lines up to an empty line,
// then exactly Content-Length bytes of JSON.
#include "pipeline/dap/framing.hpp"

#include <charconv>
#include <optional>
#include <string_view>

namespace pipette::dap {

namespace {

// One header line without its \r\n; nullopt at the end of input. A line longer than
// kMaxHeaderLine is cut there (the rest is read and dropped) and marked with `tooLong`.
std::optional<std::string> readHeaderLine(std::istream& in, bool& tooLong) {
  std::string line;
  tooLong = false;
  for (int c; (c = in.get()) != std::char_traits<char>::eof();) {
    if (c == '\n') {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return line;
    }
    if (line.size() < MessageReader::kMaxHeaderLine) line.push_back(char(c));
    else tooLong = true;
  }
  return std::nullopt;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower((unsigned char)a[i]) != std::tolower((unsigned char)b[i])) return false;
  return true;
}

// The header block's Content-Length, or the reason there is none. Reads through the empty line.
std::variant<size_t, FrameError, EndOfInput> readHeaders(std::istream& in) {
  std::optional<size_t> length;
  std::string problem;
  bool sawAnything = false;
  for (;;) {
    bool tooLong = false;
    std::optional<std::string> line = readHeaderLine(in, tooLong);
    if (!line) return EndOfInput{};
    if (line->empty()) {
      if (!sawAnything) continue;  // stray blank lines between frames
      break;
    }
    sawAnything = true;
    if (tooLong) problem = "a header line longer than " + std::to_string(MessageReader::kMaxHeaderLine) + " bytes";
    size_t colon = line->find(':');
    if (colon == std::string::npos) {
      if (problem.empty()) problem = "a header line without ':' (\"" + line->substr(0, 60) + "\")";
      continue;
    }
    if (!equalsIgnoringCase(trim(std::string_view(*line).substr(0, colon)), "Content-Length")) continue;
    std::string_view value = trim(std::string_view(*line).substr(colon + 1));
    size_t n = 0;
    auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (ec != std::errc() || end != value.data() + value.size())
      problem = "Content-Length is not a whole number (\"" + std::string(value.substr(0, 40)) + "\")";
    else
      length = n;
  }
  if (!problem.empty()) return FrameError{problem};
  if (!length) return FrameError{"a header block without Content-Length"};
  return *length;
}

}  // namespace

Frame MessageReader::next() {
  std::variant<size_t, FrameError, EndOfInput> header = readHeaders(in_);
  if (auto* e = std::get_if<FrameError>(&header)) return *e;
  if (std::holds_alternative<EndOfInput>(header)) return EndOfInput{};
  size_t length = std::get<size_t>(header);
  if (length > kMaxBody) {
    // Skip the body as declared, in pieces, so that the next frame is read from its start.
    in_.ignore(std::streamsize(length));
    if (in_.eof()) return EndOfInput{};
    return FrameError{"Content-Length " + std::to_string(length) + " is larger than the " +
                      std::to_string(kMaxBody >> 20) + " MiB a message may have; skipped"};
  }
  std::string body(length, '\0');
  in_.read(body.data(), std::streamsize(length));
  if (size_t(in_.gcount()) != length) return EndOfInput{};
  nlohmann::json message = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (message.is_discarded()) return FrameError{"the body is not valid JSON (" + std::to_string(length) + " bytes)"};
  if (!message.is_object()) return FrameError{"the body is JSON but not an object"};
  return message;
}

void MessageWriter::write(const nlohmann::json& message) {
  // Invalid UTF-8 in a string (a file name) is replaced rather than thrown on.
  std::string body = message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::lock_guard<std::mutex> lock(mutex_);
  out_ << "Content-Length: " << body.size() << "\r\n\r\n" << body;
  out_.flush();
}

}  // namespace pipette::dap
