// Info-log parsing. Lines look like `SEVERITY: location: 'token' : message`, where location is
// `name:line`, `-1:line` (the frontend's preamble) or a word like `#version`; continuation lines
// belong to the message above them.
#include "frontend/glslang_log.hpp"

#include <cctype>
#include <regex>
#include <sstream>

namespace pipette::frontend {

namespace {

struct RawMessage {
  Severity severity = Severity::Error;
  std::string location;  // text before ": " (path:line, -1:line, "#version", ...)
  std::string body;
};

bool startsWithSeverity(std::string_view line, RawMessage& m) {
  static const std::pair<std::string_view, Severity> kPrefixes[] = {
      {"ERROR: ", Severity::Error}, {"INTERNAL ERROR: ", Severity::Error},
      {"UNIMPLEMENTED: ", Severity::Error}, {"WARNING: ", Severity::Warning}, {"NOTE: ", Severity::Note}};
  for (auto [prefix, severity] : kPrefixes) {
    if (!line.starts_with(prefix)) continue;
    m.severity = severity;
    m.body = std::string(line.substr(prefix.size()));
    return true;
  }
  return false;
}

// Splits `path:12: rest` (path known) or `-1:3: rest`; returns the line or 0.
int takeLocation(std::string& body, const std::string& path, bool& inPreamble) {
  for (const std::string& name : {path, std::string("-1")}) {
    if (!body.starts_with(name + ":")) continue;
    size_t digits = name.size() + 1, end = digits;
    while (end < body.size() && std::isdigit(static_cast<unsigned char>(body[end]))) ++end;
    if (end == digits || end >= body.size() || body[end] != ':') continue;
    int line = std::stoi(body.substr(digits, end - digits));
    body = body.substr(end + 1);
    inPreamble = name == "-1";
    return line;
  }
  return 0;
}

// glslang names some operators by word; the student wrote the symbol.
std::string sourceToken(const std::string& token) {
  static const std::pair<const char*, const char*> kWords[] = {
      {"assign", "="}, {"add", "+"}, {"subtract", "-"}, {"multiply", "*"}, {"divide", "/"},
      {"add assign", "+="}, {"subtract assign", "-="}, {"multiply assign", "*="}, {"divide assign", "/="},
      {"Negate value", "-"}, {"Negate conditional", "!"}, {"Bitwise not", "~"}, {"[]", "["}};
  for (auto [word, symbol] : kWords)
    if (token == word) return symbol;
  return token;
}

// Splits ` 'token' : message` into token and message.
std::string takeToken(std::string& body) {
  size_t start = body.find_first_not_of(' ');
  if (start == std::string::npos || body[start] != '\'') return {};
  size_t close = body.find("' : ", start + 1);
  if (close == std::string::npos) return {};
  std::string token = body.substr(start + 1, close - start - 1);
  body = body.substr(close + 4);
  return token;
}

bool isNoise(const RawMessage& m, const GlslangLogContext& c) {
  const std::string& b = m.body;
  if (b.find("compilation errors.  No code generated") != std::string::npos) return true;
  if (b.find("compilation terminated") != std::string::npos) return true;
  if (c.versionForced && m.severity == Severity::Warning && b.find("deprecated") != std::string::npos) return true;
  return false;
}

Diagnostic toDiagnostic(RawMessage m, const GlslangLogContext& c) {
  Diagnostic d;
  d.severity = m.severity;
  d.file = c.path;
  bool inPreamble = false;
  d.line = takeLocation(m.body, c.path, inPreamble);
  std::string token = sourceToken(takeToken(m.body));
  size_t first = m.body.find_first_not_of(' ');
  std::string text = first == std::string::npos ? "" : m.body.substr(first);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  d.message = prettifyGlslangMessage(token.empty() ? text : "'" + token + "': " + text);
  if (text.find("memory exhausted") != std::string::npos)
    d.message = "the code nests too deeply for the parser (glslang: memory exhausted)";
  if (inPreamble) {
    d.message += " (in Pipette's legacy-GLSL preamble, line " + std::to_string(d.line) + ")";
    d.line = 0;
  } else if (d.line > 0 && c.source) {
    std::string_view lineText = c.source->line(d.line);
    d.sourceLineText = std::string(lineText);
    int col = findWordColumn(lineText, token);
    d.column = col > 0 ? col : firstTextColumn(lineText);
  }
  return d;
}

}  // namespace

std::vector<Diagnostic> parseGlslangLog(std::string_view log, const GlslangLogContext& context) {
  std::vector<RawMessage> raw;
  while (!log.empty()) {
    size_t nl = log.find('\n');
    std::string_view line = log.substr(0, nl);
    log = nl == std::string_view::npos ? std::string_view{} : log.substr(nl + 1);
    RawMessage m;
    if (startsWithSeverity(line, m)) {
      raw.push_back(std::move(m));
    } else if (!raw.empty() && !line.empty() && line.find_first_not_of(' ') != std::string_view::npos) {
      size_t start = line.find_first_not_of(' ');
      raw.back().body += " " + std::string(line.substr(start));
    }
  }
  std::vector<Diagnostic> out;
  for (RawMessage& m : raw) {
    if (isNoise(m, context)) continue;
    bool preambleWarning = m.severity != Severity::Error && m.body.starts_with("-1:");
    if (!preambleWarning) out.push_back(toDiagnostic(std::move(m), context));
  }
  return out;
}

namespace {

std::string glslType(const std::string& phrase) {
  static const std::regex kQualifiers(
      R"(\b(temp|const|global|uniform|in|out|inout|smooth|flat|noperspective|centroid|highp|mediump|lowp|volatile|coherent|readonly|writeonly)\b\s*)");
  static const std::regex kVector(R"((\d)-component vector of (float|int|uint|bool|double))");
  static const std::regex kMatrix(R"((\d)X(\d) matrix of (float|double))");
  static const std::regex kArray(R"((\d+)-element array of (.+))");
  std::string s = std::regex_replace(phrase, kQualifiers, "");
  std::smatch m;
  if (std::regex_search(s, m, kVector)) {
    std::string prefix = m[2] == "float" ? "" : m[2] == "int" ? "i" : m[2] == "uint" ? "u" : m[2] == "bool" ? "b" : "d";
    s = m.prefix().str() + prefix + "vec" + m[1].str() + m.suffix().str();
  }
  if (std::regex_search(s, m, kMatrix)) {
    std::string prefix = m[3] == "double" ? "d" : "";
    std::string dims = m[1] == m[2] ? m[1].str() : m[1].str() + "x" + m[2].str();
    s = m.prefix().str() + prefix + "mat" + dims + m.suffix().str();
  }
  if (std::regex_match(s, m, kArray)) s = m[2].str() + "[" + m[1].str() + "]";
  // A built-in's phrase keeps its storage and built-in names ("fragColor vec4 FragColor"):
  // the type is the one word that reads as one.
  static const std::regex kTypeWord(R"(^([iubd]?vec[234]|d?mat[234](x[234])?|float|int|uint|bool|double)(\[\d*\])*$)");
  std::istringstream words(s);
  std::vector<std::string> types;
  for (std::string w; words >> w;)
    if (std::regex_match(w, kTypeWord)) types.push_back(w);
  if (types.size() == 1) return types[0];
  size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? s : s.substr(a, b - a + 1);
}

}  // namespace

std::string prettifyGlslangMessage(std::string_view message) {
  // Quotes come in pairs; a quoted text that reads like one of glslang's type phrases
  // ("' temp highp 3-component vector of float'") is rewritten as a GLSL type.
  static const std::regex kLayout(R"(layout\([^)]*\)\s*)");
  std::string out;
  size_t i = 0;
  while (i < message.size()) {
    size_t open = message.find('\'', i);
    size_t close = open == std::string_view::npos ? open : message.find('\'', open + 1);
    if (close == std::string_view::npos) break;
    std::string quoted(message.substr(open + 1, close - open - 1));
    bool typePhrase = quoted.starts_with(" ") || quoted.find(" vector of ") != std::string::npos ||
                      quoted.find(" matrix of ") != std::string::npos || quoted.find("layout(") != std::string::npos;
    if (typePhrase) quoted = glslType(std::regex_replace(quoted, kLayout, ""));
    out += std::string(message.substr(i, open - i)) + "'" + quoted + "'";
    i = close + 1;
  }
  out += message.substr(i);
  return out;
}

}  // namespace pipette::frontend
