// Parsing of [test] lines into TestCommands.
#include "pipeline/shader_test/test_command.hpp"

#include <cstdlib>
#include <sstream>

namespace pipette::shader_test {

namespace {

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

std::optional<std::string> numbersFrom(const std::vector<std::string>& words, size_t first,
                                       std::vector<double>* out) {
  for (size_t i = first; i < words.size(); ++i) {
    double v;
    if (!toNumber(words[i], &v)) return "expected a number, found '" + words[i] + "'";
    out->push_back(v);
  }
  return std::nullopt;
}

std::optional<std::string> parseProbe(const std::vector<std::string>& w, TestCommand* c) {
  ProbeSpec& p = c->probe;
  size_t i = 0;
  if (w[i] == "relative") { p.relative = true; ++i; }
  if (i >= w.size() || w[i] != "probe") return "unknown probe command";
  ++i;
  if (i < w.size() && w[i] == "warn") { p.warn = true; ++i; }
  if (!p.relative && i < w.size() && w[i] == "depth") {
    std::vector<double> n;
    if (auto e = numbersFrom(w, i + 1, &n)) return e;
    if (n.size() != 3) return "probe depth takes x y depth";
    p.depth = true;
    p.channels = 1;
    p.x = n[0];
    p.y = n[1];
    p.expected[0] = n[2];
    c->kind = CommandKind::Probe;
    return std::nullopt;
  }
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

}  // namespace

std::optional<std::string> parseTestCommand(const std::string& rawLine, int lineNumber,
                                            TestCommand* c) {
  std::string line = rawLine.substr(0, rawLine.find('#'));
  c->line = lineNumber;
  c->text = rawLine;
  std::vector<std::string> w = tokenize(line);
  if (w.empty()) return "empty command";
  const std::string& first = w[0];
  auto rest = [&](size_t from) { return std::vector<std::string>(w.begin() + std::min(from, w.size()), w.end()); };
  if (first == "probe" || first == "relative") return parseProbe(w, c);
  if (first == "draw" && w.size() > 1 && w[1] == "rect") {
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
  if (first == "draw" && w.size() > 1 && w[1] == "arrays") {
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
  if (first == "uniform") {
    if (w.size() < 4) return "uniform takes TYPE NAME VALUES...";
    c->kind = CommandKind::Uniform;
    c->typeName = w[1];
    c->name = w[2];
    c->valueWords = rest(3);
    return std::nullopt;
  }
  if (first == "clear") {
    if (w.size() == 1) { c->kind = CommandKind::Clear; return std::nullopt; }
    if (w[1] == "color") { c->kind = CommandKind::ClearColor; }
    else if (w[1] == "depth") { c->kind = CommandKind::ClearDepth; }
    else return "unknown clear command '" + w[1] + "'";
    if (auto e = numbersFrom(w, 2, &c->numbers)) return e;
    if (c->numbers.size() != (c->kind == CommandKind::ClearColor ? 4u : 1u))
      return "wrong number of values for " + first + " " + w[1];
    return std::nullopt;
  }
  struct Simple { const char* word; CommandKind kind; size_t minNumbers, maxNumbers; };
  static const Simple kSimple[] = {
      {"ortho", CommandKind::Ortho, 0, 4}, {"frustum", CommandKind::Frustum, 6, 6},
      {"tolerance", CommandKind::Tolerance, 1, 4}, {"color", CommandKind::Color, 4, 4},
  };
  for (const Simple& s : kSimple) {
    if (first != s.word) continue;
    c->kind = s.kind;
    if (auto e = numbersFrom(w, 1, &c->numbers)) return e;
    if (c->numbers.size() < s.minNumbers || c->numbers.size() > s.maxNumbers ||
        (s.kind == CommandKind::Ortho && c->numbers.size() != 0 && c->numbers.size() != 4))
      return std::string("wrong number of values for ") + s.word;
    return std::nullopt;
  }
  if ((first == "enable" || first == "disable") && w.size() == 2) {
    c->kind = first == "enable" ? CommandKind::Enable : CommandKind::Disable;
    c->mode = w[1];
    return std::nullopt;
  }
  if (first == "clip" && w.size() > 1 && w[1] == "plane") {
    c->kind = CommandKind::ClipPlane;
    if (auto e = numbersFrom(w, 2, &c->numbers)) return e;
    if (c->numbers.size() != 5) return "clip plane takes i a b c d";
    return std::nullopt;
  }
  if (first == "shade" && w.size() == 3 && w[1] == "model") {
    c->kind = CommandKind::ShadeModel;
    c->mode = w[2];
    if (c->mode != "flat" && c->mode != "smooth") return "shade model is flat or smooth";
    return std::nullopt;
  }
  if (first == "texture" && w.size() >= 3) {
    c->kind = CommandKind::Texture;
    c->mode = w[1];
    c->words = rest(2);
    // The kinds piglit_textures makes; the others (integer, storage, arrays, ...) are unsupported.
    const bool made = c->mode == "checkerboard" || c->mode == "miptree" || c->mode == "shadow1D" ||
                      c->mode == "shadow2D" || (c->mode == "rgbw" && c->words[0] != "2DArray" && c->words[0] != "1DArray");
    if (!made) {
      c->kind = CommandKind::Unsupported;
      c->mode = "texture " + w[1] + (c->mode == "rgbw" ? " " + c->words[0] : "");
    }
    return std::nullopt;
  }
  if (first == "texparameter" && w.size() == 4) {
    c->kind = CommandKind::TexParameter;
    c->words = rest(1);
    return std::nullopt;
  }
  if (first == "hint") { c->kind = CommandKind::Hint; c->words = rest(1); return std::nullopt; }
  if (first == "link" && w.size() == 2 && (w[1] == "success" || w[1] == "error")) {
    c->kind = w[1] == "success" ? CommandKind::LinkSuccess : CommandKind::LinkError;
    return std::nullopt;
  }
  if (first == "depthfunc" && w.size() == 2) {
    c->kind = CommandKind::DepthFunc;
    c->mode = w[1];
    return std::nullopt;
  }
  if (first == "provoking" && w.size() == 3 && w[1] == "vertex") {
    c->kind = CommandKind::ProvokingVertex;
    c->mode = w[2];
    return std::nullopt;
  }
  // shader_runner commands for GL machinery Pipette does not have (queries, buffers, other
  // framebuffers, display lists, ...): known, and reported as unsupported rather than unknown.
  static const char* const kUnsupported[] = {
      "verify", "active", "atomic", "ssbo", "xfb", "fb", "blit", "compute", "image", "memory", "blend",
      "subuniform", "patch", "program", "newlist", "endlist", "calllist", "deletelist", "viewport",
      "light", "polygon", "resident", "vertex", "multidraw", "block", "ubo", "parameter", "texcoord", "fbfetch"};
  bool unsupported = first == "draw" && w.size() > 1 && (w[1] == "elements" || w[1] == "instanced");
  for (const char* u : kUnsupported) unsupported = unsupported || first == u;
  if (unsupported) {
    c->kind = CommandKind::Unsupported;
    c->mode = first + (w.size() > 1 ? " " + w[1] : "");
    return std::nullopt;
  }
  return "unknown command '" + line.substr(line.find_first_not_of(" \t")) + "'";
}

}  // namespace pipette::shader_test
