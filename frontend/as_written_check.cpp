// The as-written parse and the places where its verdict is adjusted to Mesa's. Each adjustment
// names the case; the corpus in tests/frontend/corpus runs the same shaders through Mesa.
#include "frontend/as_written_check.hpp"

#include <algorithm>

#include "frontend/extension_prototypes.hpp"
#include "frontend/glsl_tokens.hpp"
#include "frontend/glslang_session.hpp"
#include "frontend/unfolded_constants.hpp"

namespace pipette::frontend {

namespace {

// Integer min, max, clamp, abs and sign came with GLSL 1.30, but Mesa offers them in 1.10 and
// 1.20 too, and piglit relies on it (vs-loop-variable-iteration-limit-unroll: `i < min(n, 4)`).
// User overloads of built-in names are legal before 1.30, so they are declared as such, except
// where the student declares a function of that name.
std::string integerBuiltIns(const std::vector<std::string>& declared) {
  auto mine = [&](const char* name) { return std::find(declared.begin(), declared.end(), name) != declared.end(); };
  const std::string vectors[] = {"ivec2", "ivec3", "ivec4"};
  const std::string fields[] = {"x", "y", "z", "w"};
  auto perComponent = [&](int n, const std::string& call) {  // call uses `@` for the component
    std::string out;
    for (int i = 0; i < n; ++i) {
      std::string c = call;
      for (size_t at = c.find('@'); at != std::string::npos; at = c.find('@')) c.replace(at, 1, fields[i]);
      out += (i ? ", " : "") + c;
    }
    return out;
  };
  std::string out;
  for (const char* f : {"min", "max"}) {
    if (mine(f)) continue;
    std::string op = std::string(f) == "min" ? "<" : ">";
    out += std::string("int ") + f + "(int a, int b) { return a " + op + " b ? a : b; }\n";
    for (int n = 2; n <= 4; ++n) {
      const std::string& v = vectors[n - 2];
      out += v + " " + f + "(" + v + " a, " + v + " b) { return " + v + "(" + perComponent(n, std::string(f) + "(a.@, b.@)") + "); }\n";
      out += v + " " + f + "(" + v + " a, int b) { return " + f + "(a, " + v + "(b)); }\n";
    }
  }
  if (!mine("clamp") && !mine("min") && !mine("max")) {  // clamp is built on the two above
    out += "int clamp(int x, int lo, int hi) { return min(max(x, lo), hi); }\n";
    for (const std::string& v : vectors) {
      out += v + " clamp(" + v + " x, " + v + " lo, " + v + " hi) { return min(max(x, lo), hi); }\n";
      out += v + " clamp(" + v + " x, int lo, int hi) { return min(max(x, lo), hi); }\n";
    }
  }
  for (const char* f : {"abs", "sign"}) {
    if (mine(f)) continue;
    out += std::string("int ") + f + "(int x) { return " + (std::string(f) == "abs" ? "x < 0 ? -x : x" : "x > 0 ? 1 : x < 0 ? -1 : 0") + "; }\n";
    for (int n = 2; n <= 4; ++n)
      out += vectors[n - 2] + " " + f + "(" + vectors[n - 2] + " x) { return " + vectors[n - 2] + "(" + perComponent(n, std::string(f) + "(x.@)") + "); }\n";
  }
  return out;
}

// What glslang's OpenGL rules need to agree with Mesa, before the student's first line.
std::string preambleFor(const VersionDirective& version, ShaderStage stage, const SourceText& text) {
  std::string preamble;
  // GLSL 1.10 and 1.20 give vertex shaders texture2DLod() and the other *Lod lookups (1.20
  // section 8.7); glslang 12 offers them only with GL_ARB_shader_texture_lod, which is what a
  // fragment shader needs for them.
  if (!version.es && version.number < 130 && stage == ShaderStage::Vertex)
    preamble += "#extension GL_ARB_shader_texture_lod : enable\n";
  if (!version.es && version.number < 130) preamble += integerBuiltIns(declaredFunctionNames(tokenizeGlsl(text.text())));
  // Functions an #extension gives that glslang declares only at a later version.
  preamble += extensionPrototypes(version, stage, text.text());
  return preamble;
}

// GLSL 1.20 brought float suffixes (1.0f); Mesa takes them in 1.10 with a warning, and glslang
// refuses them. Pipette follows Mesa: the suffixes are left out of the text glslang reads, and
// the first one gets a warning, since stricter drivers refuse it.
void dropFloatSuffixes(const SourceText& text, const std::string& path, std::vector<SourceInsertion>& corrections,
                       std::vector<Diagnostic>& warnings) {
  int count = 0;
  size_t first = 0;
  for (const GlslToken& t : tokenizeGlsl(text.text())) {
    bool suffixed = t.kind == GlslToken::Kind::Number && (t.text.ends_with("f") || t.text.ends_with("F")) &&
                    !t.text.starts_with("0x") && !t.text.starts_with("0X") && t.text.find_first_of(".eE") != std::string_view::npos;
    if (!suffixed) continue;
    corrections.push_back({t.offset + t.text.size() - 1, "", 1});
    if (count++ == 0) first = t.offset;
  }
  if (count == 0) return;
  SourcePosition p = text.positionOf(first);
  warnings.push_back({Severity::Warning, path, p.line, p.column,
                      "float suffixes like 'f' came with GLSL 1.20; Mesa accepts them in GLSL 1.10, stricter drivers "
                      "do not (write 1.0, not 1.0f)" + (count > 1 ? " (" + std::to_string(count - 1) + " more below)" : std::string()),
                      std::string(text.line(p.line))});
}

}  // namespace

std::vector<Diagnostic> checkAsWritten(const ShaderSource& source, const SourceText& text,
                                       const VersionDirective& version, std::span<const SourceInsertion> corrections) {
  LoweringPlan plan;  // glslang reads the #version line itself
  if (!version.present) plan.version = version.number, plan.compatibility = version.profile == "compatibility";
  plan.es = version.es;
  // A version a wrapper names for a text without #version is forced: glslang takes a default
  // version of 3.00 es only as GLSL ES 1.00's missing #version line, and refuses it.
  plan.forceVersion = !version.present && version.number != 110 && version.number != 100;
  plan.preamble = preambleFor(version, source.stage, text);
  plan.insertions.assign(corrections.begin(), corrections.end());
  std::vector<Diagnostic> diagnostics;
  if (!version.es && version.number < 120) dropFloatSuffixes(text, source.path, plan.insertions, diagnostics);
  // With the unfolded-const retries: glslang stops at its first error, so a const it cannot fold
  // would hide whatever comes after it.
  parseShader(source, text, plan, false, GlslangTarget::OpenGl, diagnostics);
  return diagnostics;
}

}  // namespace pipette::frontend
