// Building the preamble: scan the student's identifiers, close over the legacy table's
// dependencies, then emit `#define gl_X pipette_X` and a declaration for each name used,
// unless the student redeclares it (e.g. `flat out vec4 gl_FrontColor;`, `varying vec4 gl_TexCoord[4];`).
#include "frontend/shader_lowering.hpp"

#include <algorithm>
#include <set>

#include "frontend/glsl_tokens.hpp"
#include "frontend/legacy_builtins.hpp"

namespace pipette::frontend {

namespace {

struct UsageScan {
  std::set<std::string, std::less<>> identifiers;
  std::set<std::string, std::less<>> redeclared;  // legacy names that follow their type name
};

UsageScan scanUsage(std::string_view text) {
  UsageScan scan;
  std::vector<GlslToken> tokens = tokenizeGlsl(text);
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i].kind != GlslToken::Kind::Identifier) continue;
    scan.identifiers.emplace(tokens[i].text);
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
  if (plan.forceVersion && version.present) plan.commentOutLine = version.line;
  UsageScan scan = scanUsage(text);
  std::set<const LegacyBuiltin*> used;
  for (const LegacyBuiltin& b : legacyBuiltins())
    if (scan.identifiers.count(b.glName) && legacyRole(b, stage) != LegacyRole::None) addWithNeeds(b, used);
  addKeywordMacros(scan, stage, plan.preamble);
  for (const LegacyBuiltin& b : legacyBuiltins()) {
    if (!used.count(&b)) continue;
    plan.preamble += preambleEntry(b, legacyRole(b, stage), scan.redeclared.count(b.glName) > 0);
    if (scan.identifiers.count(b.glName)) plan.legacyNames.emplace_back(b.glName);
  }
  return plan;
}

std::string textForGlslang(const LoweringPlan& plan, std::string_view text) {
  std::string out(text);
  if (plan.commentOutLine <= 0) return out;
  size_t start = 0;
  for (int line = 1; line < plan.commentOutLine && start != std::string::npos; ++line) {
    start = out.find('\n', start);
    if (start != std::string::npos) ++start;
  }
  if (start == std::string::npos) return out;
  size_t hash = out.find('#', start);
  if (hash != std::string::npos) out.insert(hash, "//");  // "#version 100" -> "//#version 100"
  return out;
}

}  // namespace pipette::frontend
