// Building the preamble: scan the student's identifiers, close over the legacy table's
// dependencies, then emit `#define gl_X pipette_X` and a declaration for each name used,
// unless the student redeclares it (e.g. `flat out vec4 gl_FrontColor;`, `varying vec4 gl_TexCoord[4];`).
// Then the token rewrites of the text itself (array sizes, do-while braces, float literals),
// applied by textForGlslang without moving a line.
#include "frontend/shader_lowering.hpp"

#include <algorithm>
#include <set>

#include "frontend/do_while_scope.hpp"
#include "frontend/extension_prototypes.hpp"
#include "frontend/float_literals.hpp"
#include "frontend/glsl_tokens.hpp"
#include "frontend/legacy_builtins.hpp"
#include "frontend/later_keywords.hpp"
#include "frontend/legacy_texture_wrappers.hpp"
#include "frontend/shadow_depth_mode.hpp"
#include "frontend/unsized_array_initializers.hpp"

namespace pipette::frontend {

namespace {

struct UsageScan {
  std::set<std::string, std::less<>> identifiers;
  std::set<std::string, std::less<>> redeclared;  // legacy names that follow their type name
  // Words used as variable names somewhere: followed by punctuation other than '(' (as in
  // `float lowp = 0.5;`), unlike a keyword, which is followed by a name (`lowp float x`).
  std::set<std::string, std::less<>> usedAsNames;
};

UsageScan scanUsage(const std::vector<GlslToken>& tokens) {
  UsageScan scan;
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i].kind != GlslToken::Kind::Identifier) continue;
    scan.identifiers.emplace(tokens[i].text);
    bool lastOnLine = i + 1 == tokens.size() || tokens[i + 1].line != tokens[i].line;
    if (!lastOnLine && tokens[i + 1].kind == GlslToken::Kind::Punct && tokens[i + 1].text != "(")
      scan.usedAsNames.emplace(tokens[i].text);
    const LegacyBuiltin* b = findLegacyBuiltin(tokens[i].text);
    if (b && i > 0 && tokens[i - 1].text == b->type && !b->type.empty())
      scan.redeclared.emplace(tokens[i].text);
  }
  return scan;
}

void addWithNeeds(const LegacyBuiltin& b, std::set<const LegacyBuiltin*>& used) {
  if (!used.insert(&b).second) return;
  std::string_view needs = b.needs;
  while (!needs.empty()) {
    size_t space = needs.find(' ');
    if (const LegacyBuiltin* n = findLegacyBuiltin(needs.substr(0, space))) addWithNeeds(*n, used);
    needs = space == std::string_view::npos ? std::string_view{} : needs.substr(space + 1);
  }
}

std::string declarationFor(const LegacyBuiltin& b, LegacyRole role) {
  std::string decl;
  if (b.location >= 0) decl += "layout(location = " + std::to_string(b.location) + ") ";
  decl += role == LegacyRole::Input ? "in " : role == LegacyRole::Output ? "out " : "uniform ";
  if (!b.type.starts_with("pipette_")) decl += "highp ";
  decl += std::string(b.type) + " " + std::string(b.loweredName);
  if (b.arraySize > 0) decl += "[" + std::to_string(b.arraySize) + "]";
  return decl + ";\n";
}

std::string preambleEntry(const LegacyBuiltin& b, LegacyRole role, bool redeclared) {
  std::string glName(b.glName), lowered(b.loweredName);
  switch (role) {
    case LegacyRole::None: return {};
    case LegacyRole::Function: return "#define " + glName + lowered + "\n";
    case LegacyRole::Constant: return "#define " + glName + " " + lowered + "\n";
    case LegacyRole::Struct:
      return "#define " + glName + " " + lowered + "\nstruct " + lowered + " " + std::string(b.type) + ";\n";
    default: break;
  }
  std::string entry = "#define " + glName + " " + lowered + "\n";
  if (!redeclared) entry += declarationFor(b, role);
  return entry;
}

// Words that are keywords at the version glslang is forced to but identifiers in the version
// the student wrote (later_keywords.hpp) are renamed so they stay identifiers.
bool becameKeyword(const LaterKeyword& k, const VersionDirective& version, int forcedVersion) {
  if (version.es) return k.esToo && version.number == 100;
  int written = version.present ? version.number : 110;
  return k.desktopSince > written && k.desktopSince <= forcedVersion;
}

// `texture` was an ordinary identifier before GLSL 1.30 and in GLSL ES 1.00.
bool textureIsIdentifier(const UsageScan& scan, const VersionDirective& version) {
  bool old = version.es ? version.number == 100 : (!version.present || version.number < 130);
  return old && scan.usedAsNames.count("texture") > 0;
}

// Type names of Vulkan GLSL (GL_KHR_vulkan_glsl) that glslang reserves in every dialect.
constexpr std::string_view kVulkanTypeNames[] = {"sampler", "samplerShadow", "subpassInput"};

void renameLaterKeywords(const UsageScan& scan, const VersionDirective& version, int forcedVersion,
                         std::string& preamble) {
  for (std::string_view word : kVulkanTypeNames)
    if (scan.usedAsNames.count(word)) preamble += "#define " + std::string(word) + " pipette_" + std::string(word) + "\n";
  for (const LaterKeyword& k : laterKeywords())
    if (scan.usedAsNames.count(k.word) && becameKeyword(k, version, forcedVersion))
      preamble += "#define " + std::string(k.word) + " pipette_" + std::string(k.word) + "\n";
}

void addKeywordMacros(const UsageScan& scan, ShaderStage stage, std::string& preamble) {
  if (scan.identifiers.count("attribute") && stage == ShaderStage::Vertex) preamble += "#define attribute in\n";
  if (scan.identifiers.count("varying"))
    preamble += stage == ShaderStage::Vertex ? "#define varying out\n" : "#define varying in\n";
}

}  // namespace

LoweringPlan planLowering(const VersionDirective& version, ShaderStage stage, std::string_view text) {
  LoweringPlan plan;
  if (version.es && (version.number == 100 || version.number == 300)) {
    plan.forceVersion = true, plan.version = 310, plan.es = true;
  } else if (!version.es && (!version.present || version.number < 330 || version.profile == "compatibility")) {
    plan.forceVersion = true, plan.version = std::max(330, version.number), plan.es = false;
  }
  // An extension whose functions glslang declares only from a later version raises the parse to it.
  int needed = loweringVersionForExtensions(version, stage, text);
  if (!version.es && needed > std::max(plan.version, version.number))
    plan.forceVersion = true, plan.version = needed, plan.es = false;
  if (plan.forceVersion && version.present) plan.commentOutLine = version.line;
  std::vector<GlslToken> tokens = tokenizeGlsl(text);
  UsageScan scan = scanUsage(tokens);
  DepthModeLookups depthModes = findDepthModeLookups(tokens);
  plan.insertions = sizeUnsizedUniformArrays(tokens);
  for (std::vector<SourceInsertion> more : {scopeDoWhileBodies(tokens), roundFloatLiterals(tokens),
                                            hideUnknownExtensionLines(version, stage, text)})
    plan.insertions.insert(plan.insertions.end(), more.begin(), more.end());
  std::set<const LegacyBuiltin*> used;
  for (const LegacyBuiltin& b : legacyBuiltins())
    if (scan.identifiers.count(b.glName) && legacyRole(b, stage) != LegacyRole::None) addWithNeeds(b, used);
  addKeywordMacros(scan, stage, plan.preamble);
  bool wrapTextures = plan.forceVersion && textureIsIdentifier(scan, version);
  plan.preamble += depthModeDeclarations(depthModes);
  for (const LegacyBuiltin& b : legacyBuiltins()) {
    if (!used.count(&b)) continue;
    bool wrap = wrapTextures || b.glName.starts_with("shadow");
    auto depthMode = depthModes.arity.find(b.glName);
    bool withMode = depthMode != depthModes.arity.end();
    std::string wrappers = wrap ? legacyTextureWrappers(b.glName, withMode) : "";
    if (!wrappers.empty() && withMode)
      plan.preamble += wrappers + depthModeMacro(b.glName, depthMode->second);
    else if (!wrappers.empty())
      plan.preamble += wrappers + "#define " + std::string(b.glName) + " pipette_" + std::string(b.glName) + "\n";
    else
      plan.preamble += preambleEntry(b, legacyRole(b, stage), scan.redeclared.count(b.glName) > 0);
    if (scan.identifiers.count(b.glName)) plan.legacyNames.emplace_back(b.glName);
  }
  renameLaterKeywords(scan, version, plan.forceVersion ? plan.version : 0, plan.preamble);
  if (wrapTextures) plan.preamble += "#define texture pipette_texture\n";
  return plan;
}

std::string textForGlslang(const LoweringPlan& plan, std::string_view text) {
  std::vector<SourceInsertion> insertions = plan.insertions;
  if (plan.commentOutLine > 0) {  // "#version 100" -> "//#version 100"
    size_t start = 0;
    for (int line = 1; line < plan.commentOutLine && start != std::string_view::npos; ++line) {
      start = text.find('\n', start);
      if (start != std::string_view::npos) ++start;
    }
    size_t hash = start == std::string_view::npos ? start : text.find('#', start);
    if (hash != std::string_view::npos) insertions.push_back({hash, "//"});
  }
  // From the end, so that the offsets of the earlier ones still hold (at one offset, a
  // replacement first, so that a pure insertion there lands before it).
  std::stable_sort(insertions.begin(), insertions.end(), [](auto& a, auto& b) {
    return a.offset != b.offset ? a.offset > b.offset : a.replaced > b.replaced;
  });
  std::string out(text);
  for (const SourceInsertion& insertion : insertions)
    if (insertion.offset + insertion.replaced <= out.size()) out.replace(insertion.offset, insertion.replaced, insertion.text);
  return out;
}

}  // namespace pipette::frontend
