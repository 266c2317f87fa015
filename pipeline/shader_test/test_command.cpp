// Parsing of [test] lines into TestCommands: the line's first word picks a parser from a
// table, one parser per shader_runner command; the commands Pipette knows but does not run
// become Unsupported, so the file is skipped rather than failed.
#include "pipeline/shader_test/test_command.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <string_view>

#include "pipeline/shader_test/program_uniforms.hpp"

namespace pipette::shader_test {

namespace {

// One [test] line: its words (parentheses, commas and semicolons dropped) and its text
// without the comment.
struct Line {
  std::vector<std::string> w;
  std::string text;

  std::vector<std::string> from(size_t first) const {
    return std::vector<std::string>(w.begin() + std::min(first, w.size()), w.end());
  }
  // Words that start like a command but do not make one.
  std::string unknown() const { return "unknown command '" + text.substr(text.find_first_not_of(" \t")) + "'"; }
};

using Result = std::optional<std::string>;  // the error message, if any

std::vector<std::string> tokenize(const std::string& line) {
  std::string cleaned = line;
  for (char& c : cleaned)
    if (c == '(' || c == ')' || c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
  std::istringstream in(cleaned);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

bool toNumber(const std::string& w, double* out) {
  char* end = nullptr;
  *out = std::strtod(w.c_str(), &end);
  if (end != w.c_str() && *end == 0) return true;
  // Hex integers (uniform uint 0xffffffff).
  if (w.size() > 2 && w[0] == '0' && (w[1] == 'x' || w[1] == 'X')) {
    *out = static_cast<double>(std::strtoull(w.c_str(), &end, 16));
    return *end == 0;
  }
  return false;
}

Result numbersFrom(const std::vector<std::string>& words, size_t first, std::vector<double>* out) {
  for (size_t i = first; i < words.size(); ++i) {
    double v;
    if (!toNumber(words[i], &v)) return "expected a number, found '" + words[i] + "'";
    out->push_back(v);
  }
  return std::nullopt;
}

// probe [warn] depth x y d
Result parseProbeDepth(const std::vector<std::string>& w, size_t i, TestCommand* c) {
  ProbeSpec& p = c->probe;
  std::vector<double> n;
  if (auto e = numbersFrom(w, i, &n)) return e;
  if (n.size() != 3) return "probe depth takes x y depth";
  p.depth = true;
  p.channels = 1;
  p.x = n[0];
  p.y = n[1];
  p.expected[0] = n[2];
  c->kind = CommandKind::Probe;
  return std::nullopt;
}

// [relative] probe [warn] [all] [rect] rgb|rgba [x y [w h]] values, or probe depth.
Result parseProbe(const Line& l, TestCommand* c) {
  const std::vector<std::string>& w = l.w;
  ProbeSpec& p = c->probe;
  size_t i = 0;
  if (w[i] == "relative") { p.relative = true; ++i; }
  if (i >= w.size() || w[i] != "probe") return "unknown probe command";
  ++i;
  if (i < w.size() && w[i] == "warn") { p.warn = true; ++i; }
  if (!p.relative && i < w.size() && w[i] == "depth") return parseProbeDepth(w, i + 1, c);
  if (i < w.size() && w[i] == "all") { p.all = true; ++i; }
  if (i < w.size() && w[i] == "rect") { p.rect = true; ++i; }
  if (i >= w.size() || (w[i] != "rgb" && w[i] != "rgba"))
    return "expected 'rgb' or 'rgba' in the probe";
  p.channels = w[i] == "rgb" ? 3 : 4;
  ++i;
  std::vector<double> n;
  if (auto e = numbersFrom(w, i, &n)) return e;
  size_t position = p.all ? 0 : (p.rect ? 4 : 2);
  // A few piglit files give rgb probes four values; the fourth is ignored, as piglit does.
  if (n.size() < position + p.channels) return "too few values for the probe";
  if (n.size() > position + 4) return "too many values for the probe";
  if (!p.all) {
    p.x = n[0];
    p.y = n[1];
    if (p.rect) { p.w = n[2]; p.h = n[3]; }
  }
  for (int k = 0; k < p.channels; ++k) p.expected[k] = n[position + k];
  c->kind = CommandKind::Probe;
  return std::nullopt;
}

// draw rect [ortho] [tex] x y w h [tx ty tw th]
Result parseDrawRect(const std::vector<std::string>& w, TestCommand* c) {
  c->kind = CommandKind::DrawRect;
  size_t i = 2;
  for (; i < w.size() && (w[i] == "ortho" || w[i] == "tex" || w[i] == "patch"); ++i) {
    if (w[i] == "ortho") c->ortho = true;
    if (w[i] == "tex") c->tex = true;
    if (w[i] == "patch") return "'draw rect patch' needs tessellation, which Pipette does not have";
  }
  if (auto e = numbersFrom(w, i, &c->numbers)) return e;
  if (c->numbers.size() != (c->tex ? 8u : 4u))
    return c->tex ? "draw rect tex takes x y w h tx ty tw th" : "draw rect takes x y w h";
  return std::nullopt;
}

// draw arrays [instanced] MODE first count [instances]
Result parseDrawArrays(const std::vector<std::string>& w, TestCommand* c) {
  c->kind = CommandKind::DrawArrays;
  size_t i = 2;
  if (i < w.size() && w[i] == "instanced") { c->instanced = true; ++i; }
  if (i >= w.size()) return "draw arrays needs a primitive mode";
  c->mode = w[i++];
  if (auto e = numbersFrom(w, i, &c->numbers)) return e;
  if (c->numbers.size() != (c->instanced ? 3u : 2u))
    return c->instanced ? "draw arrays instanced takes MODE first count instances" : "draw arrays takes MODE first count";
  return std::nullopt;
}

Result unsupported(const Line& l, TestCommand* c) {
  c->kind = CommandKind::Unsupported;
  c->mode = l.w[0] + (l.w.size() > 1 ? " " + l.w[1] : "");
  return std::nullopt;
}

// draw rect ..., draw arrays ...; draw elements and draw instanced need buffers Pipette lacks.
Result parseDraw(const Line& l, TestCommand* c) {
  const std::string second = l.w.size() > 1 ? l.w[1] : "";
  if (second == "rect") return parseDrawRect(l.w, c);
  if (second == "arrays") return parseDrawArrays(l.w, c);
  if (second == "elements" || second == "instanced") return unsupported(l, c);
  return l.unknown();
}

// uniform TYPE NAME values...
Result parseUniform(const Line& l, TestCommand* c) {
  if (l.w.size() < 4) return "uniform takes TYPE NAME VALUES...";
  c->kind = CommandKind::Uniform;
  c->typeName = l.w[1];
  c->name = l.w[2];
  c->valueWords = l.from(3);
  // A wrong count is the file's mistake; the runner reports it with its line before anything
  // runs (or, with piglit's leniency, warns).
  c->countMismatch = uniformCountError(*c).value_or("");
  return std::nullopt;
}

// clear | clear color r g b a | clear depth d
Result parseClear(const Line& l, TestCommand* c) {
  const std::vector<std::string>& w = l.w;
  if (w.size() == 1) { c->kind = CommandKind::Clear; return std::nullopt; }
  if (w[1] == "color") c->kind = CommandKind::ClearColor;
  else if (w[1] == "depth") c->kind = CommandKind::ClearDepth;
  else return "unknown clear command '" + w[1] + "'";
  if (auto e = numbersFrom(w, 2, &c->numbers)) return e;
  if (c->numbers.size() != (c->kind == CommandKind::ClearColor ? 4u : 1u))
    return "wrong number of values for " + w[0] + " " + w[1];
  return std::nullopt;
}

// A command word followed by numbers only: how many it takes.
template <CommandKind kKind, size_t kMin, size_t kMax>
Result parseNumbers(const Line& l, TestCommand* c) {
  c->kind = kKind;
  if (auto e = numbersFrom(l.w, 1, &c->numbers)) return e;
  const size_t n = c->numbers.size();
  if (n < kMin || n > kMax || (kKind == CommandKind::Ortho && n != 0 && n != 4))  // ortho: none or l r b t
    return "wrong number of values for " + l.w[0];
  return std::nullopt;
}

// enable CAP | disable CAP
Result parseEnable(const Line& l, TestCommand* c) {
  if (l.w.size() != 2) return l.unknown();
  c->kind = l.w[0] == "enable" ? CommandKind::Enable : CommandKind::Disable;
  c->mode = l.w[1];
  return std::nullopt;
}

// clip plane i a b c d
Result parseClipPlane(const Line& l, TestCommand* c) {
  if (l.w.size() < 2 || l.w[1] != "plane") return l.unknown();
  c->kind = CommandKind::ClipPlane;
  if (auto e = numbersFrom(l.w, 2, &c->numbers)) return e;
  if (c->numbers.size() != 5) return "clip plane takes i a b c d";
  return std::nullopt;
}

// shade model flat|smooth
Result parseShadeModel(const Line& l, TestCommand* c) {
  if (l.w.size() != 3 || l.w[1] != "model") return l.unknown();
  c->kind = CommandKind::ShadeModel;
  c->mode = l.w[2];
  if (c->mode != "flat" && c->mode != "smooth") return "shade model is flat or smooth";
  return std::nullopt;
}

// texture KIND unit ...: the kinds piglit_textures makes; the others (integer, storage,
// arrays, ...) are unsupported.
Result parseTexture(const Line& l, TestCommand* c) {
  if (l.w.size() < 3) return l.unknown();
  c->kind = CommandKind::Texture;
  c->mode = l.w[1];
  c->words = l.from(2);
  const bool made = c->mode == "checkerboard" || c->mode == "miptree" || c->mode == "shadow1D" ||
                    c->mode == "shadow2D" || (c->mode == "rgbw" && c->words[0] != "2DArray" && c->words[0] != "1DArray");
  if (!made) {
    c->kind = CommandKind::Unsupported;
    c->mode = "texture " + l.w[1] + (c->mode == "rgbw" ? " " + c->words[0] : "");
  }
  return std::nullopt;
}

// texparameter TARGET PARAM VALUE
Result parseTexParameter(const Line& l, TestCommand* c) {
  if (l.w.size() != 4) return l.unknown();
  c->kind = CommandKind::TexParameter;
  c->words = l.from(1);
  return std::nullopt;
}

// hint ... (accepted, no effect)
Result parseHint(const Line& l, TestCommand* c) {
  c->kind = CommandKind::Hint;
  c->words = l.from(1);
  return std::nullopt;
}

// link success | link error
Result parseLink(const Line& l, TestCommand* c) {
  if (l.w.size() != 2 || (l.w[1] != "success" && l.w[1] != "error")) return l.unknown();
  c->kind = l.w[1] == "success" ? CommandKind::LinkSuccess : CommandKind::LinkError;
  return std::nullopt;
}

// depthfunc GL_LESS
Result parseDepthFunc(const Line& l, TestCommand* c) {
  if (l.w.size() != 2) return l.unknown();
  c->kind = CommandKind::DepthFunc;
  c->mode = l.w[1];
  return std::nullopt;
}

// provoking vertex first|last
Result parseProvokingVertex(const Line& l, TestCommand* c) {
  if (l.w.size() != 3 || l.w[1] != "vertex") return l.unknown();
  c->kind = CommandKind::ProvokingVertex;
  c->mode = l.w[2];
  return std::nullopt;
}

struct CommandParser {
  std::string_view word;  // the line's first word
  Result (*parse)(const Line&, TestCommand*);
};

const CommandParser kParsers[] = {
    {"probe", parseProbe},
    {"relative", parseProbe},
    {"draw", parseDraw},
    {"uniform", parseUniform},
    {"clear", parseClear},
    {"ortho", parseNumbers<CommandKind::Ortho, 0, 4>},
    {"frustum", parseNumbers<CommandKind::Frustum, 6, 6>},
    {"tolerance", parseNumbers<CommandKind::Tolerance, 1, 4>},
    {"color", parseNumbers<CommandKind::Color, 4, 4>},
    {"enable", parseEnable},
    {"disable", parseEnable},
    {"clip", parseClipPlane},
    {"shade", parseShadeModel},
    {"texture", parseTexture},
    {"texparameter", parseTexParameter},
    {"hint", parseHint},
    {"link", parseLink},
    {"depthfunc", parseDepthFunc},
    {"provoking", parseProvokingVertex},
};

// shader_runner commands for GL machinery Pipette does not have (queries, buffers, other
// framebuffers, display lists, ...): known, and reported as unsupported rather than unknown.
constexpr std::string_view kUnsupported[] = {
    "verify", "active", "atomic", "ssbo", "xfb", "fb", "blit", "compute", "image", "memory", "blend",
    "subuniform", "patch", "program", "newlist", "endlist", "calllist", "deletelist", "viewport",
    "light", "polygon", "resident", "vertex", "multidraw", "block", "ubo", "parameter", "texcoord", "fbfetch"};

}  // namespace

std::optional<std::string> parseTestCommand(const std::string& rawLine, int lineNumber, TestCommand* c) {
  Line l{{}, rawLine.substr(0, rawLine.find('#'))};
  c->line = lineNumber;
  c->text = rawLine;
  l.w = tokenize(l.text);
  if (l.w.empty()) return "empty command";
  for (const CommandParser& p : kParsers)
    if (l.w[0] == p.word) return p.parse(l, c);
  if (std::find(std::begin(kUnsupported), std::end(kUnsupported), l.w[0]) != std::end(kUnsupported)) return unsupported(l, c);
  return l.unknown();
}

}  // namespace pipette::shader_test
