// compileShader: the frontend's own checks first (NUL byte, #version, macro bombs), then the
// shader as written at its own version (as_written_check.hpp), the lowering plan, glslang
// for SPIR-V (parsing again for consts it cannot fold), the AST checks glslang
// reports without a line (missing main, recursion), SPIR-V generation, validation, optional
// optimization, reflection, and the checks of what the shader writes and divides.
#include "frontend/glsl_compiler.hpp"

#include <algorithm>
#include <cctype>
#include <exception>

#include <spirv/unified1/spirv.hpp>

#include "frontend/actionable_errors.hpp"
#include "frontend/as_written_check.hpp"
#include "frontend/ast_facts.hpp"
#include "frontend/glsl_tokens.hpp"
#include "frontend/glslang_session.hpp"
#include "frontend/implementation_limits.hpp"
#include "frontend/integer_division.hpp"
#include "frontend/large_stack_thread.hpp"
#include "frontend/legacy_builtins.hpp"
#include "frontend/macro_guard.hpp"
#include "frontend/output_checks.hpp"
#include "frontend/shader_lowering.hpp"
#include "frontend/spirv_passes.hpp"
#include "frontend/spirv_sampler_structs.hpp"
#include "frontend/spirv_validator.hpp"
#include "frontend/unfolded_constants.hpp"
#include "frontend/uniform_initializers.hpp"
#include "frontend/version_directive.hpp"

namespace pipette::frontend {

namespace {

constexpr size_t kMaxSourceBytes = size_t(4) << 20;

bool checkSource(const SourceText& source, const std::string& path, std::vector<Diagnostic>& diagnostics) {
  if (source.text().size() > kMaxSourceBytes) {
    diagnostics.push_back({Severity::Error, path, 0, 0, "the file is larger than 4 MB; is it really a shader?", ""});
    return false;
  }
  if (auto nul = source.firstNul()) {
    diagnostics.push_back({Severity::Error, path, nul->line, nul->column,
                           "the file contains a NUL byte (is it a binary file or saved as UTF-16?); "
                           "glslang would silently ignore everything after it",
                           std::string(source.line(nul->line).substr(0, nul->column - 1))});
    return false;
  }
  if (auto bad = checkVersionDirective(findVersionDirective(source), source, path)) {
    diagnostics.push_back(*bad);
    return false;
  }
  if (auto bomb = checkMacroExpansion(source, path)) {
    diagnostics.push_back(*bomb);
    return false;
  }
  return true;
}

// OpExecutionMode %main OriginUpperLeft -> OriginLowerLeft: gl_FragCoord as in OpenGL.
void useLowerLeftOrigin(std::vector<uint32_t>& words) {
  for (size_t i = 5; i < words.size();) {
    uint32_t op = words[i] & 0xffff, count = words[i] >> 16;
    if (count == 0) return;
    if (op == spv::OpExecutionMode && count >= 3 && words[i + 2] == spv::ExecutionModeOriginUpperLeft)
      words[i + 2] = spv::ExecutionModeOriginLowerLeft;
    i += count;
  }
}

// Where the student declared each interface variable, and whether the location was explicit.
// Whether `smooth`, `flat` or `noperspective` is written before the declared name on its line
// (glslang marks every varying smooth, and SPIR-V has no decoration for it).
bool hasInterpolationQualifier(const SourceText& source, int line, int column) {
  if (line <= 0 || column <= 0) return false;
  std::string_view before = source.line(line).substr(0, size_t(column - 1));
  for (std::string_view word : {"smooth", "flat", "noperspective"}) {
    size_t at = before.find(word);
    while (at != std::string_view::npos) {
      bool startOk = at == 0 || !(std::isalnum(static_cast<unsigned char>(before[at - 1])) || before[at - 1] == '_');
      size_t end = at + word.size();
      bool endOk = end >= before.size() || !(std::isalnum(static_cast<unsigned char>(before[end])) || before[end] == '_');
      if (startOk && endOk) return true;
      at = before.find(word, at + 1);
    }
  }
  return false;
}

// A member of a named interface block ("Data.color", "Data[1].color"): where the member is
// declared inside `Data { ... }`; npos when it is not found.
size_t findBlockMember(const std::vector<GlslToken>& tokens, const std::string& name) {
  std::string block = name.substr(0, name.find_first_of(".[")), member = name.substr(name.rfind('.') + 1);
  for (size_t i = 0; i + 1 < tokens.size(); ++i) {
    if (tokens[i].text != block || tokens[i + 1].text != "{") continue;
    for (size_t k = i + 2; k < tokens.size() && tokens[k].text != "}"; ++k)
      if (tokens[k].text == member && tokens[k].kind == GlslToken::Kind::Identifier) return tokens[k].offset;
  }
  return std::string_view::npos;
}

void annotateDeclarations(const AstFacts& facts, const SourceText& source, std::vector<StageVariable>& vars) {
  std::vector<GlslToken> tokens = tokenizeGlsl(source.text());
  for (StageVariable& v : vars) {
    if (!v.builtIn.empty()) continue;
    if (v.memberIndex >= 0 && v.name.find('.') != std::string::npos) {
      if (size_t at = findBlockMember(tokens, v.name); at != std::string_view::npos) {
        SourcePosition p = source.positionOf(at);
        v.declarationLine = p.line, v.declarationColumn = p.column;
      }
      v.explicitInterpolation = hasInterpolationQualifier(source, v.declarationLine, v.declarationColumn);
      continue;
    }
    for (const GlobalDeclaration& g : facts.globals) {
      if (g.name != v.name) continue;
      v.explicitLocation = g.explicitLocation && !v.legacy;
      v.declarationLine = g.line, v.declarationColumn = g.column;
    }
    size_t offset = std::string_view::npos;
    if (v.declarationLine == 0 || v.legacy) offset = findIdentifier(source.text(), v.displayName);
    if (offset != std::string_view::npos) {
      SourcePosition p = source.positionOf(offset);
      v.declarationLine = p.line, v.declarationColumn = p.column;
    }
    v.explicitInterpolation = hasInterpolationQualifier(source, v.declarationLine, v.declarationColumn);
  }
}

// SPIR-V keeps a uniform bool as a uint; restore the GLSL type the student declared.
void restoreBoolUniforms(const AstFacts& facts, std::vector<UniformVariable>& uniforms) {
  for (UniformVariable& u : uniforms) {
    std::string path = u.name;
    for (size_t open = path.find('['); open != std::string::npos; open = path.find('['))
      path.erase(open, path.find(']', open) - open + 1);
    if (!u.blockName.empty() && u.blockName != "gl_DefaultUniformBlock" && path.starts_with(u.blockName + "."))
      path = path.substr(u.blockName.size() + 1);
    if (std::find(facts.boolUniforms.begin(), facts.boolUniforms.end(), path) == facts.boolUniforms.end()) continue;
    u.scalarKind = ScalarKind::Bool;
    u.typeName = u.componentCount == 1 ? "bool" : "bvec" + std::to_string(u.componentCount);
  }
}

bool finishSpirv(const CompileOptions& options, CompiledShader& out) {
  mergeSamplerStructTwins(out.spirv);  // a struct with a sampler member: glslang declares it twice
  if (auto invalid = validateSpirv(out.spirv, out.path)) {
    out.diagnostics.push_back(*invalid);
    return false;
  }
  if (options.optimize) optimizeSpirv(out.spirv, out.path, out.diagnostics);
  if (hasErrors(out.diagnostics)) return false;
  if (out.stage == ShaderStage::Fragment) useLowerLeftOrigin(out.spirv);
  if (auto invalid = validateSpirvForOpenGl(out.spirv, out.path)) {
    out.diagnostics.push_back(*invalid);
    return false;
  }
  return true;
}

// glslang warns that it drops uniform initializers; read them another way and drop the
// warning instead, since the values are honoured (UniformData starts from them).
void honourUniformInitializers(ShaderStage stage, CompiledShader& out) {
  auto dropped = [](const Diagnostic& d) { return isDroppedInitializerWarning(d.message); };
  if (std::none_of(out.diagnostics.begin(), out.diagnostics.end(), dropped)) return;
  out.reflection.uniformInitializers = readUniformInitializers(out.sourceText, stage);
  out.diagnostics.erase(std::remove_if(out.diagnostics.begin(), out.diagnostics.end(), dropped), out.diagnostics.end());
}

// The student heard about their shader from the as-written parse; of the lowered parse's messages
// only its errors (what Pipette cannot lower) and the dropped-initializer warning that
// honourUniformInitializers acts on are kept. Its other warnings are about the lowered text.
void keepLoweringMessages(const std::vector<Diagnostic>& lowered, std::vector<Diagnostic>& out) {
  for (const Diagnostic& d : lowered)
    if (d.severity == Severity::Error || isDroppedInitializerWarning(d.message)) out.push_back(d);
}

void compileInto(const ShaderSource& src, const CompileOptions& options, CompiledShader& out) {
  SourceText source(src.text);
  out.sourceText = source.text();
  if (!checkSource(source, src.path, out.diagnostics)) return;
  VersionDirective version = findVersionDirective(source, src.versionWhenAbsent);
  LoweringPlan plan = planLowering(version, src.stage, source.text());
  out.legacyNames = plan.legacyNames;
  std::vector<Diagnostic> asWritten;
  if (!src.generatedByPipette()) asWritten = checkAsWritten(src, source, version, plan.insertions);
  makeDiagnosticsActionable(asWritten, source, version, src.stage);
  out.diagnostics.insert(out.diagnostics.end(), asWritten.begin(), asWritten.end());
  if (hasErrors(out.diagnostics)) return;
  std::vector<Diagnostic> lowered;
  ParsedShader parsed = parseShader(src, source, plan, options.debugInfo, GlslangTarget::Spirv, lowered);
  keepLoweringMessages(lowered, out.diagnostics);
  if (!parsed.ok) return;
  GlslangSession& session = *parsed.session;
  out.glslVersion = session.version();
  out.es = session.es();
  AstFacts facts = session.astFacts();
  std::vector<Diagnostic> astErrors = checkEntryPointAndRecursion(facts, source, src.path);
  out.diagnostics.insert(out.diagnostics.end(), astErrors.begin(), astErrors.end());
  if (hasErrors(out.diagnostics)) return;
  if (!session.link(out.diagnostics) || !session.generateSpirv(out.spirv, out.diagnostics)) return;
  if (!finishSpirv(options, out)) return;
  out.reflection = reflectSpirv(out.spirv);
  annotateDeclarations(facts, source, out.reflection.inputs);
  annotateDeclarations(facts, source, out.reflection.outputs);
  restoreBoolUniforms(facts, out.reflection.uniforms);
  honourUniformInitializers(src.stage, out);
  std::vector<Diagnostic> outputs = checkOutputWrites(facts, out.reflection, src.stage, source, src.path);
  std::vector<Diagnostic> divisions =
      findTruncatingDivisions(*session.intermediate(), source, parsed.plan->insertions, src.path);
  std::vector<Diagnostic> limits = checkImplementationLimits(out.reflection, src.stage, src.path);
  for (const std::vector<Diagnostic>* more : {&outputs, &divisions, &limits})
    out.diagnostics.insert(out.diagnostics.end(), more->begin(), more->end());
  out.ok = !hasErrors(out.diagnostics);
}

}  // namespace

CompiledShader compileShader(const ShaderSource& source, const CompileOptions& options) {
  CompiledShader out;
  out.stage = source.stage;
  out.path = source.path;
  out.sourceMap = source.sourceMap;
  runWithLargeStack([&] {
    try {
      compileInto(source, options, out);
    } catch (const std::exception& e) {
      out.diagnostics.push_back({Severity::Error, source.path, 0, 0, std::string("internal error: ") + e.what(), ""});
    }
  });
  if (!out.ok) out.spirv.clear();
  return out;
}

}  // namespace pipette::frontend
