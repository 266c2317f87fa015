// Finding the shadow lookups that can take their sampler's depth mode, on the student's
// tokens: uniform shadow sampler declarations, then every use of each legacy shadow name.
// Anything the scan does not understand keeps the old luminance-only lowering, which always
// compiles, so a shader never fails because of this.
#include "frontend/shadow_depth_mode.hpp"

#include <set>
#include <vector>

#include "frontend/legacy_builtins.hpp"

namespace pipette::frontend {

namespace {

using Kind = GlslToken::Kind;
using Tokens = std::span<const GlslToken>;

bool isShadowSamplerType(std::string_view t) { return t == "sampler1DShadow" || t == "sampler2DShadow"; }

bool isShadowLookup(std::string_view name) {
  const LegacyBuiltin* b = findLegacyBuiltin(name);
  return b && b->glName.starts_with("shadow");
}

// shadow<D>[Proj](s, p[, bias]) and shadow<D>[Proj]Lod(s, p, lod) (GLSL 1.20 8.7).
bool takesArgumentCount(std::string_view name, int count) {
  return name.ends_with("Lod") ? count == 3 : count == 2 || count == 3;
}

struct SamplerDeclarations {
  std::map<std::string, int, std::less<>> uniforms;  // name -> array size (0: none, -1: not a literal)
  std::set<std::string, std::less<>> others;          // parameters and anything else of a shadow type
};

// Whether the declaration holding the type at `typeIndex` is a `uniform` one: the qualifiers
// before it, back to the start of the statement or of a parameter.
bool declaredUniform(Tokens tokens, size_t typeIndex) {
  for (size_t i = typeIndex; i-- > 0;) {
    std::string_view t = tokens[i].text;
    if (t == "uniform") return true;
    if (t == ";" || t == "{" || t == "}" || t == "(" || t == "," || tokens[i].text.starts_with("#")) return false;
  }
  return false;
}

// The names declared after a shadow sampler type: `tex`, `a, b`, `arr[4]`.
void readDeclarators(Tokens tokens, size_t i, bool uniform, SamplerDeclarations& out) {
  while (i < tokens.size() && tokens[i].kind == Kind::Identifier) {
    std::string name(tokens[i].text);
    int size = 0;
    ++i;
    if (i < tokens.size() && tokens[i].text == "[") {
      bool literal = i + 2 < tokens.size() && tokens[i + 1].kind == Kind::Number && tokens[i + 2].text == "]";
      size = literal ? std::atoi(std::string(tokens[i + 1].text).c_str()) : -1;
      while (i < tokens.size() && tokens[i].text != "]") ++i;
      if (i < tokens.size()) ++i;
    }
    if (!uniform) out.others.insert(name);
    else if (!out.uniforms.emplace(name, size).second) out.uniforms[name] = -1;  // declared twice: unsure which
    if (!uniform || i >= tokens.size() || tokens[i].text != ",") return;
    ++i;
  }
}

SamplerDeclarations findShadowSamplers(Tokens tokens) {
  SamplerDeclarations out;
  for (size_t i = 0; i < tokens.size(); ++i)
    if (tokens[i].kind == Kind::Identifier && isShadowSamplerType(tokens[i].text))
      readDeclarators(tokens, i + 1, declaredUniform(tokens, i), out);
  return out;
}

// The arguments of the call whose '(' is at `open`: token ranges split at top-level commas;
// nullopt-like empty result when the parentheses do not close.
std::vector<Tokens> callArguments(Tokens tokens, size_t open) {
  std::vector<Tokens> args;
  int depth = 0;
  size_t start = open + 1;
  for (size_t i = open; i < tokens.size(); ++i) {
    std::string_view t = tokens[i].text;
    if (t == "(" || t == "[" || t == "{") ++depth;
    if (t == ")" || t == "]" || t == "}") --depth;
    if ((depth == 1 && t == ",") || depth == 0) {
      args.push_back(tokens.subspan(start, i - start));
      start = i + 1;
    }
    if (depth == 0) return args;
  }
  return {};
}

// `tex` or `tex[index]` for an index with no side effect (the macro repeats the argument).
// Returns the sampler name, or empty.
std::string_view samplerArgument(Tokens arg, const SamplerDeclarations& samplers) {
  if (arg.empty() || arg[0].kind != Kind::Identifier) return {};
  auto it = samplers.uniforms.find(arg[0].text);
  if (it == samplers.uniforms.end() || it->second < 0 || samplers.others.count(arg[0].text)) return {};
  bool indexed = arg.size() > 1;
  if (indexed != (it->second > 0)) return {};
  if (indexed) {
    if (arg.size() < 4 || arg[1].text != "[" || arg.back().text != "]") return {};
    for (const GlslToken& t : arg.subspan(2, arg.size() - 3)) {
      std::string_view s = t.text;
      bool sideEffect = s == "(" || s == "[" || s == "++" || s == "--" || s == "=" ||
                        (s.size() == 2 && s[1] == '=' && s != "==" && s != "!=" && s != "<=" && s != ">=");
      if (sideEffect) return {};
    }
  }
  return arg[0].text;
}

}  // namespace

std::string depthModeUniformName(std::string_view samplerName) {
  return "pipette_depthMode_" + std::string(samplerName);
}

bool isDepthModeUniform(std::string_view uniformName) {
  return uniformName.starts_with(depthModeUniformName(""));
}

DepthModeLookups findDepthModeLookups(Tokens tokens) {
  SamplerDeclarations samplers = findShadowSamplers(tokens);
  std::map<std::string, int, std::less<>> arity;
  std::set<std::string, std::less<>> refused;
  std::vector<std::pair<std::string_view, std::string_view>> calls;  // (lookup, sampler)
  for (size_t i = 0; i < tokens.size(); ++i) {
    std::string_view name = tokens[i].text;
    if (tokens[i].kind != Kind::Identifier || !isShadowLookup(name) || refused.count(name)) continue;
    std::vector<Tokens> args;
    if (i + 1 < tokens.size() && tokens[i + 1].text == "(") args = callArguments(tokens, i + 1);
    int count = int(args.size());
    std::string_view sampler = args.empty() ? std::string_view{} : samplerArgument(args[0], samplers);
    auto known = arity.find(name);
    if (sampler.empty() || !takesArgumentCount(name, count) || (known != arity.end() && known->second != count)) {
      refused.emplace(name);
      continue;
    }
    arity.emplace(name, count);
    calls.emplace_back(name, sampler);
  }
  DepthModeLookups out;
  for (const auto& [name, count] : arity)
    if (!refused.count(name)) out.arity.emplace(name, count);
  for (const auto& [name, sampler] : calls)
    if (out.arity.count(name)) out.samplerArrays.emplace(sampler, samplers.uniforms.find(sampler)->second);
  return out;
}

std::string depthModeDeclarations(const DepthModeLookups& lookups) {
  if (lookups.empty()) return {};
  std::string out;
  for (const auto& [sampler, size] : lookups.samplerArrays)
    out += "uniform highp int " + depthModeUniformName(sampler) + (size > 0 ? "[" + std::to_string(size) + "]" : "") + ";\n";
  return out;
}

std::string depthModeMacro(std::string_view name, int arity) {
  std::string params = arity == 2 ? "s, p" : "s, p, x";
  return "#define " + std::string(name) + "(" + params + ") pipette_" + std::string(name) + "(" + params + ", " +
         depthModeUniformName("") + "##s)\n";
}

std::string depthModeResult(std::string_view r, std::string_view mode) {
  std::string m(mode), v(r);
  static_assert(int(DepthModeCode::Intensity) == 1 && int(DepthModeCode::Alpha) == 2 && int(DepthModeCode::Red) == 3);
  return "(" + m + " == 1 ? vec4(" + v + ") : " + m + " == 2 ? vec4(0.0, 0.0, 0.0, " + v + ") : " + m +
         " == 3 ? vec4(" + v + ", 0.0, 0.0, 1.0) : vec4(vec3(" + v + "), 1.0))";
}

}  // namespace pipette::frontend
