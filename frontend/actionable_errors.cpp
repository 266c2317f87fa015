// The rewrites of makeDiagnosticsActionable, each on the message glslang's log gave (already in the
// frontend's "'token': text" form) and the student's tokens.
#include "frontend/actionable_errors.hpp"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <set>

#include "frontend/builtin_functions.hpp"
#include "frontend/closest_name.hpp"
#include "frontend/glsl_tokens.hpp"
#include "frontend/legacy_builtins.hpp"
#include "frontend/version_hints.hpp"

namespace pipette::frontend {

namespace {

struct Context {
  const SourceText& text;
  const VersionDirective& version;
  ShaderStage stage;
  std::vector<GlslToken> tokens;
  std::optional<BuiltInFunctions> builtIns;  // made on first need: glslang writes ~200 KB of prototypes

  const BuiltInFunctions& functions() {
    if (!builtIns) builtIns.emplace(version, stage);
    return *builtIns;
  }
};

// "'name': text" -> name; empty when the message names no token.
std::string quotedToken(const std::string& message) {
  if (!message.starts_with("'")) return {};
  size_t close = message.find("': ", 1);
  return close == std::string::npos ? std::string() : message.substr(1, close - 1);
}

// --- syntax errors ------------------------------------------------------------------------

// A bison token name of glslang's grammar as the student would write it.
std::string glslTokenName(std::string_view name) {
  static const std::pair<std::string_view, std::string_view> kNames[] = {
      {"SEMICOLON", "';'"}, {"COMMA", "','"}, {"LEFT_PAREN", "'('"}, {"RIGHT_PAREN", "')'"},
      {"LEFT_BRACE", "'{'"}, {"RIGHT_BRACE", "'}'"}, {"LEFT_BRACKET", "'['"}, {"RIGHT_BRACKET", "']'"},
      {"DOT", "'.'"}, {"COLON", "':'"}, {"EQUAL", "'='"}, {"BANG", "'!'"}, {"DASH", "'-'"}, {"PLUS", "'+'"},
      {"STAR", "'*'"}, {"SLASH", "'/'"}, {"PERCENT", "'%'"}, {"LEFT_ANGLE", "'<'"}, {"RIGHT_ANGLE", "'>'"},
      {"QUESTION", "'?'"}, {"TILDE", "'~'"}, {"CARET", "'^'"}, {"AMPERSAND", "'&'"}, {"VERTICAL_BAR", "'|'"},
      {"INC_OP", "'++'"}, {"DEC_OP", "'--'"}, {"EQ_OP", "'=='"}, {"NE_OP", "'!='"}, {"LE_OP", "'<='"},
      {"GE_OP", "'>='"}, {"AND_OP", "'&&'"}, {"OR_OP", "'||'"}, {"ADD_ASSIGN", "'+='"}, {"SUB_ASSIGN", "'-='"},
      {"MUL_ASSIGN", "'*='"}, {"DIV_ASSIGN", "'/='"}, {"IDENTIFIER", "name"}, {"TYPE_NAME", "type name"},
      {"FLOATCONSTANT", "number"}, {"INTCONSTANT", "number"}, {"UINTCONSTANT", "number"},
      {"DOUBLECONSTANT", "number"}, {"BOOLCONSTANT", "true or false"}, {"$end", "end of file"}};
  for (auto [bison, glsl] : kNames)
    if (name == bison) return std::string(glsl);
  std::string word(name);  // keywords: ELSE -> 'else'
  std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return "'" + word + "'";
}

// "syntax error, unexpected ELSE, expecting RIGHT_BRACE" -> "syntax error: unexpected 'else', expected '}'".
std::string prettifySyntaxError(const std::string& message) {
  size_t unexpected = message.find("unexpected ");
  if (unexpected == std::string::npos) return message;
  std::string rest = message.substr(unexpected + 11);
  size_t comma = rest.find(", expecting ");
  std::string what = glslTokenName(rest.substr(0, comma));
  std::string out = "syntax error: unexpected " + what;
  if (comma == std::string::npos) return out;
  std::string expected = rest.substr(comma + 12), list;
  for (size_t at = 0; at <= expected.size();) {
    size_t next = expected.find(" or ", at);
    std::string one = expected.substr(at, next == std::string::npos ? std::string::npos : next - at);
    list += (list.empty() ? "" : " or ") + glslTokenName(one);
    if (next == std::string::npos) break;
    at = next + 4;
  }
  return out + ", expected " + list;
}

bool cannotEndStatement(std::string_view t) {
  static const std::set<std::string_view> kOpen = {";", "{", "}", ",", "(", "[", "=", "+", "-", "*", "/", "%", "<",
                                                   ">", "<=", ">=", "==", "!=", "&&", "||", "^^", "?", ":", "!", "&",
                                                   "|", "^", "+=", "-=", "*=", "/=", "#", "."};
  return kOpen.count(t) > 0;
}

// glslang notices a missing ';' at the next token; when that token starts a line, the `;` the
// student forgot belongs right after the last token of the line before.
bool pointAtMissingSemicolon(Diagnostic& d, const Context& c) {
  if (d.message.find("expecting") == std::string::npos || d.message.find("SEMICOLON") == std::string::npos) return false;
  auto first = std::find_if(c.tokens.begin(), c.tokens.end(), [&](const GlslToken& t) { return t.line == d.line; });
  if (first == c.tokens.begin() || first == c.tokens.end()) return false;
  const GlslToken& before = *(first - 1);
  if (before.line >= d.line || cannotEndStatement(before.text)) return false;
  auto lineStart = std::find_if(c.tokens.begin(), c.tokens.end(), [&](const GlslToken& t) { return t.line == before.line; });
  if (lineStart->text == "#") return false;  // a preprocessor line
  SourcePosition end = c.text.positionOf(before.offset + before.text.size());
  d.line = end.line, d.column = end.column;
  d.sourceLineText = std::string(c.text.line(end.line));
  d.message = "missing ';' at the end of this line";
  return true;
}

// "unexpected IDENTIFIER" on a line with a word of a later version (`flat varying`,
// `layout(location = 0) in` in 1.30): that word.
const GlslToken* laterKeywordOnLine(const Diagnostic& d, const Context& c) {
  for (const GlslToken& t : c.tokens)
    if (t.line == d.line && t.kind == GlslToken::Kind::Identifier && !keywordHint(t.text, c.version).empty()) return &t;
  return nullptr;
}

void explainSyntaxError(Diagnostic& d, const Context& c) {
  if (pointAtMissingSemicolon(d, c)) return;
  const GlslToken* later = d.message.find("unexpected IDENTIFIER") != std::string::npos ? laterKeywordOnLine(d, c) : nullptr;
  bool elseWithoutIf = d.message.find("unexpected ELSE") != std::string::npos;
  bool endOfFile = d.message.find("unexpected $end") != std::string::npos || d.message.find("pre-mature EOF") != std::string::npos;
  d.message = prettifySyntaxError(d.message);
  if (later) {
    std::string word(later->text);
    d.message = "syntax error: unexpected name '" + word + "' (" + keywordHint(word, c.version) + "; this shader is " +
                dialectName(c.version) + ")";
    d.column = c.text.positionOf(later->offset).column;
  }
  if (elseWithoutIf) d.message += " (an 'else' must follow an if's statement or its closing '}': is a '}' missing before it?)";
  if (!endOfFile) return;
  long open = std::count_if(c.tokens.begin(), c.tokens.end(), [](const GlslToken& t) { return t.text == "{"; }) -
              std::count_if(c.tokens.begin(), c.tokens.end(), [](const GlslToken& t) { return t.text == "}"; });
  if (open > 0) d.message += " (the file ends with " + std::to_string(open) + " '{' not closed: a '}' is missing)";
}

// --- names --------------------------------------------------------------------------------

std::vector<std::string> studentIdentifiers(const std::vector<GlslToken>& tokens, const std::string& except) {
  std::set<std::string, std::less<>> names;
  for (const GlslToken& t : tokens)
    if (t.kind == GlslToken::Kind::Identifier && t.text != except) names.emplace(t.text);
  return {names.begin(), names.end()};
}

std::string didYouMean(const std::string& name, const std::vector<std::string>& candidates) {
  std::string closest = closestName(name, candidates);
  return closest.empty() ? "" : "; did you mean '" + closest + "'?";
}

// What a core or ES shader writes instead of a compatibility-profile name.
std::string legacyReplacement(const LegacyBuiltin& b, ShaderStage stage) {
  switch (legacyRole(b, stage)) {
    case LegacyRole::Input: return "declare an 'in' variable of your own and feed it";
    case LegacyRole::Output:
      return b.glName.starts_with("gl_Frag") ? "declare 'out vec4 fragColor;' and assign that"
                                             : "declare an 'out' variable of your own";
    case LegacyRole::Uniform: return "declare a uniform of your own and set it";
    case LegacyRole::Function:
      if (b.glName == "ftransform") return "compute the position from matrix uniforms of your own";
      if (b.glName.starts_with("shadow")) return "use 'texture', which returns a float for a shadow sampler";
      return "use '" + std::string(b.loweredName.substr(1)) + "'";
    default: return "";
  }
}

void explainLegacyName(Diagnostic& d, const std::string& name, const Context& c) {
  const LegacyBuiltin* b = findLegacyBuiltin(name);
  if (!b || b->glName == "gl_DepthRange") return;
  if (legacyRole(*b, c.stage) == LegacyRole::None) {
    bool fragmentOnly = legacyRole(*b, ShaderStage::Fragment) != LegacyRole::None;
    d.message += " ('" + name + "' exists only in " + (fragmentOnly ? "fragment" : "vertex") + " shaders)";
    return;
  }
  if (!c.version.es && !isCoreProfile(c.version)) return;
  std::string where = dialectName(c.version);
  d.message += " ('" + name + "' is not part of " + where + ": " + legacyReplacement(*b, c.stage) +
               (c.version.es ? "" : ", or write '#version " + std::to_string(c.version.number) + " compatibility'") + ")";
}

void explainUndeclaredIdentifier(Diagnostic& d, const std::string& name, const Context& c) {
  if (findLegacyBuiltin(name)) return explainLegacyName(d, name, c);
  if (std::string hint = keywordHint(name, c.version); !hint.empty())
    return void(d.message += " (" + hint + "; this shader is " + dialectName(c.version) + ")");
  static const std::pair<std::string_view, ShaderStage> kStageBuiltIns[] = {
      {"gl_Position", ShaderStage::Vertex},   {"gl_PointSize", ShaderStage::Vertex},
      {"gl_VertexID", ShaderStage::Vertex},   {"gl_InstanceID", ShaderStage::Vertex},
      {"gl_FragCoord", ShaderStage::Fragment}, {"gl_FrontFacing", ShaderStage::Fragment},
      {"gl_PointCoord", ShaderStage::Fragment}, {"gl_FragDepth", ShaderStage::Fragment}};
  for (auto [builtIn, stage] : kStageBuiltIns)
    if (name == builtIn && stage != c.stage)
      return void(d.message += std::string(" ('") + name + "' exists only in " + stageName(stage) + " shaders)");
  std::vector<std::string> candidates = studentIdentifiers(c.tokens, name);
  for (const LegacyBuiltin& b : legacyBuiltins()) candidates.emplace_back(b.glName);
  for (auto [builtIn, stage] : kStageBuiltIns) candidates.emplace_back(builtIn);
  d.message += didYouMean(name, candidates);
}

// Desktop GLSL converts int to float implicitly from 1.20 on; GLSL 1.10 and GLSL ES never do.
bool implicitConversions(const VersionDirective& v) { return !v.es && v.number >= 120; }

// The first integer literal among the arguments of the call of `name` on the error's line.
std::string intLiteralArgument(const Diagnostic& d, const std::string& name, const Context& c) {
  for (size_t i = 0; i + 1 < c.tokens.size(); ++i) {
    if (c.tokens[i].line != d.line || c.tokens[i].text != name || c.tokens[i + 1].text != "(") continue;
    int depth = 0;
    for (size_t k = i + 1; k < c.tokens.size(); ++k) {
      std::string_view t = c.tokens[k].text;
      depth += t == "(" ? 1 : t == ")" ? -1 : 0;
      if (depth == 0) break;
      bool argumentStart = c.tokens[k - 1].text == "(" || c.tokens[k - 1].text == ",";
      bool integer = c.tokens[k].kind == GlslToken::Kind::Number && t.find_first_not_of("0123456789") == std::string_view::npos;
      if (depth == 1 && argumentStart && integer && k + 1 < c.tokens.size() &&
          (c.tokens[k + 1].text == "," || c.tokens[k + 1].text == ")"))
        return std::string(t);
    }
  }
  return {};
}

// The declared type of the call's first argument when it is a plain variable (`texture(skybox,
// ...)` with `uniform samplerCube skybox;`), else empty.
std::string firstArgumentType(const Diagnostic& d, const std::string& name, const Context& c) {
  for (size_t i = 0; i + 3 < c.tokens.size(); ++i) {
    if (c.tokens[i].line != d.line || c.tokens[i].text != name || c.tokens[i + 1].text != "(") continue;
    if (c.tokens[i + 3].text != "," && c.tokens[i + 3].text != ")") return {};
    std::string_view argument = c.tokens[i + 2].text;
    for (size_t k = 1; k < c.tokens.size(); ++k)
      if (c.tokens[k].text == argument && c.tokens[k - 1].kind == GlslToken::Kind::Identifier &&
          c.tokens[k].offset < c.tokens[i].offset)
        return std::string(c.tokens[k - 1].text);
    return {};
  }
  return {};
}

// "no matching overloaded function found" is glslang's message both for a call whose arguments
// fit no overload and for a name that is no function at all. True for the latter.
bool explainNoMatchingFunction(Diagnostic& d, const std::string& name, Context& c, std::vector<Diagnostic>& notes) {
  std::vector<std::string> userFunctions = declaredFunctionNames(c.tokens);
  bool user = std::find(userFunctions.begin(), userFunctions.end(), name) != userFunctions.end();
  std::vector<std::string> declaredAbove = declaredFunctionNames(c.tokens, d.line);
  if (user && std::find(declaredAbove.begin(), declaredAbove.end(), name) == declaredAbove.end()) {
    d.message = "'" + name + "' is called before it is declared: GLSL wants a function (or its prototype, e.g. '" +
                "float " + name + "(float x);') above its first call";
    return true;
  }
  const BuiltInFunctions& builtIns = c.functions();
  // glslang 12 keeps texture2D(sampler2D, vec2, float) in 4.20 core, where the specification
  // and Mesa have no texture2D at all.
  const LegacyBuiltin* legacy = findLegacyBuiltin(name);
  bool removed = legacy && (c.version.es ? c.version.number >= 300 : isCoreProfile(c.version) && c.version.number >= 420);
  if (!user && (!builtIns.has(name) || removed)) {
    d.message = "'" + name + "': no function with this name is declared";
    if (findLegacyBuiltin(name)) {
      explainLegacyName(d, name, c);
    } else if (isCoreProfile(c.version) && BuiltInFunctions(c.version, c.stage, "compatibility").has(name)) {
      d.message += " in " + dialectName(c.version) + " (it is a compatibility-profile function: write '#version " +
                   std::to_string(c.version.number) + " compatibility')";
    } else if (std::string later = laterFunctionHint(name, c.version, c.stage); !later.empty()) {
      d.message += " in " + dialectName(c.version) + " (" + later + ")";
    } else {  // the student's own functions first: a typo of theirs is likelier than of a built-in
      std::string mine = didYouMean(name, userFunctions);
      d.message += !mine.empty() ? mine : didYouMean(name, builtIns.names());
    }
    return true;
  }
  d.message = "'" + name + "': no overload takes arguments of these types";
  if (!implicitConversions(c.version))
    if (std::string literal = intLiteralArgument(d, name, c); !literal.empty())
      d.message += " (" + conversionHint(c.version, literal) + ")";
  if (user) return false;
  std::vector<std::string> overloads = builtIns.overloads(name);
  // With the first argument a variable of a known type, only the overloads that take it.
  std::string first = firstArgumentType(d, name, c);
  std::vector<std::string> fitting;
  for (const std::string& o : overloads)
    if (!first.empty() && (o.find("(" + first + ",") != std::string::npos || o.find("(" + first + ")") != std::string::npos))
      fitting.push_back(o);
  if (!fitting.empty()) overloads = fitting;
  std::string list;
  for (size_t i = 0; i < overloads.size() && i < 8; ++i) list += (i ? ", " : "") + overloads[i];
  if (overloads.size() > 8) list += ", ...";
  std::string which = fitting.empty() ? "the built-in '" + name + "' is " : "for a " + first + ", '" + name + "' is ";
  notes.push_back({Severity::Note, d.file, d.line, d.column, which + list, ""});
  return false;
}

// What replaces `attribute` and `varying` (GLSL 1.30's in/out); empty for other words.
std::string inPlaceOf(const std::string& word, ShaderStage stage) {
  if (word == "attribute") return "in";
  if (word == "varying") return stage == ShaderStage::Vertex ? "out" : "in";
  return {};
}

// "attribute deprecated in version 130; may be removed in future release": what to write
// instead, and a column at the word.
void explainDeprecation(Diagnostic& d, const Context& c) {
  size_t deprecated = d.message.find(" deprecated in version ");
  if (deprecated == std::string::npos) return;
  std::string word = d.message.substr(0, deprecated);
  if (word.size() > 2 && word.front() == '\'' && word.ends_with("':")) word = word.substr(1, word.size() - 3);
  int since = std::atoi(d.message.c_str() + deprecated + 23);
  VersionDirective then = c.version;
  then.number = since, then.profile.clear();
  std::string instead = inPlaceOf(word, c.stage);
  d.message = "'" + word + "' is deprecated since " + dialectName(then) +
              (instead.empty() ? "" : ": write '" + instead + "'") +
              " (the core profile from GLSL 4.20 and GLSL ES 3.00 refuse it)";
  if (int column = findWordColumn(d.sourceLineText, word); column > 0) d.column = column;
}

// "'float' : type requires declaration of default precision qualifier": a GLSL ES fragment
// shader has no default float precision.
void explainMissingPrecision(Diagnostic& d) {
  std::string type = quotedToken(d.message);
  d.message = "no precision for '" + type + "': a GLSL ES fragment shader has no default precision for " + type +
              "; put 'precision mediump " + type + ";' at the top";
}

// "'switch' : Reserved word.": reserved here, a keyword in a later version.
void explainReservedWord(Diagnostic& d, const std::string& word, const Context& c) {
  d.message = "'" + word + "' is a reserved word in " + dialectName(c.version);
  if (!inPlaceOf(word, c.stage).empty())
    d.message += ": write '" + inPlaceOf(word, c.stage) + "'";
  else if (std::string later = keywordHint(word, c.version); !later.empty())
    d.message += " (" + later + ")";
}

// A conversion or operator error between an int and a float type.
bool mixesIntAndFloat(const std::string& message) {
  bool conversion = message.find("cannot convert") != std::string::npos || message.find("wrong operand types") != std::string::npos;
  bool hasInt = message.find("'int'") != std::string::npos || message.find("'ivec") != std::string::npos;
  bool hasFloat = message.find("'float'") != std::string::npos || message.find("'vec") != std::string::npos;
  return conversion && hasInt && hasFloat;
}

// One error, by glslang's message; a name found undeclared goes into `undeclared`.
void explainError(Diagnostic& d, Context& c, std::vector<Diagnostic>& notes, std::set<std::string, std::less<>>& undeclared) {
  std::string token = quotedToken(d.message);
  const std::string& m = d.message;
  if (m.find("syntax error") != std::string::npos) {
    explainSyntaxError(d, c);
  } else if (m.ends_with("undeclared identifier") && !token.empty()) {
    undeclared.insert(token);
    explainUndeclaredIdentifier(d, token, c);
  } else if (m.ends_with("type requires declaration of default precision qualifier") && !token.empty()) {
    explainMissingPrecision(d);
  } else if (token == "non-constant initializer") {
    d.message = "'non-constant initializer': a 'const' must be initialized with a constant expression (drop "
                "'const' to compute the value when the shader runs)";
  } else if (m.ends_with("not supported for this version or the enabled extensions") && !token.empty()) {
    std::string hint = featureHint(token, c.version, c.stage);
    d.message = hint.empty() ? "'" + token + "' is not available in " + dialectName(c.version) : hint;
  } else if (m.find("no longer supported in core profile") != std::string::npos && !inPlaceOf(token, c.stage).empty()) {
    d.message += ": write '" + inPlaceOf(token, c.stage) + "'";
  } else if (m.ends_with("Reserved word.") && !token.empty()) {
    explainReservedWord(d, token, c);
  } else if (size_t ext = m.find("required extension not requested: "); ext != std::string::npos) {
    d.message += " (put '#extension " + m.substr(ext + 34) + " : enable' at the top of the file)";
  } else if (!implicitConversions(c.version) && mixesIntAndFloat(m)) {
    d.message += " (" + conversionHint(c.version) + ")";
  } else if (m.ends_with("no matching overloaded function found") && !token.empty()) {
    if (explainNoMatchingFunction(d, token, c, notes)) undeclared.insert(token);
  }
}

// --- follow-ons ---------------------------------------------------------------------------

bool mentionsAny(int line, const std::set<std::string, std::less<>>& names, const Context& c) {
  for (const GlslToken& t : tokenizeGlsl(c.text.line(line)))
    if (names.count(t.text)) return true;
  return false;
}

}  // namespace

void makeDiagnosticsActionable(std::vector<Diagnostic>& diagnostics, const SourceText& text,
                               const VersionDirective& version, ShaderStage stage) {
  Context c{text, version, stage, tokenizeGlsl(text.text()), std::nullopt};
  std::vector<Diagnostic> out;
  std::set<int> errorLines;
  std::set<std::string, std::less<>> undeclared;
  for (Diagnostic& d : diagnostics) {
    if (d.severity == Severity::Warning) explainDeprecation(d, c);
    if (d.severity != Severity::Error || d.line <= 0) {
      out.push_back(std::move(d));
      continue;
    }
    // Follow-ons: another error on a line already reported, or on one using a name reported undeclared.
    if (errorLines.count(d.line) || mentionsAny(d.line, undeclared, c)) continue;
    errorLines.insert(d.line);
    std::vector<Diagnostic> notes;
    explainError(d, c, notes, undeclared);
    out.push_back(std::move(d));
    out.insert(out.end(), notes.begin(), notes.end());
  }
  // A warning on a line that has an error says less than the error ("deprecated" next to "removed").
  out.erase(std::remove_if(out.begin(), out.end(),
                           [&](const Diagnostic& d) { return d.severity == Severity::Warning && errorLines.count(d.line); }),
            out.end());
  diagnostics = std::move(out);
}

}  // namespace pipette::frontend
