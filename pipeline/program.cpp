// buildProgram(): compile both stages, link-check them, decode both modules.
#include "pipeline/program.hpp"

namespace pipette::pipeline {

namespace {

// GL uniforms belong to the program, not to a stage: an initializer written in one stage is
// the starting value of the same uniform declared (without one) in the other.
void shareUniformInitializers(frontend::Reflection& a, frontend::Reflection& b) {
  auto missing = [](const frontend::Reflection& r, const std::string& name) {
    for (const frontend::UniformInitializer& i : r.uniformInitializers)
      if (i.name == name) return false;
    return true;
  };
  std::vector<frontend::UniformInitializer> toA, toB;
  for (const frontend::UniformInitializer& i : b.uniformInitializers)
    if (missing(a, i.name)) toA.push_back(i);
  for (const frontend::UniformInitializer& i : a.uniformInitializers)
    if (missing(b, i.name)) toB.push_back(i);
  a.uniformInitializers.insert(a.uniformInitializers.end(), toA.begin(), toA.end());
  b.uniformInitializers.insert(b.uniformInitializers.end(), toB.begin(), toB.end());
}

}  // namespace

bool decodeShader(const frontend::CompiledShader& shader, std::shared_ptr<const interp::Module>& out,
                std::vector<frontend::Diagnostic>& diagnostics) {
  interp::DecodeResult r = interp::decodeModule(shader.spirv);
  if (r.error) {
    frontend::Diagnostic d;
    d.severity = frontend::Severity::Error;
    d.file = shader.path;
    d.line = static_cast<int>(r.error->where.line);
    d.column = static_cast<int>(r.error->where.column);
    // The interpreter prefixes "file:line:" itself when it knows them; keep the message plain.
    std::string message = r.error->message;
    size_t colon = message.find(": ");
    if (d.line > 0 && colon != std::string::npos && message.rfind(shader.path, 0) == 0)
      message = message.substr(colon + 2);
    d.message = "Pipette cannot run this shader: " + message;
    if (d.line > 0) {  // the student's line, for the caret
      size_t at = 0;
      for (int l = 1; l < d.line && at != std::string::npos; ++l) {
        at = shader.sourceText.find('\n', at);
        if (at != std::string::npos) ++at;
      }
      if (at != std::string::npos)
        d.sourceLineText = shader.sourceText.substr(at, shader.sourceText.find('\n', at) - at);
    }
    diagnostics.push_back(d);
    return false;
  }
  out = r.module;
  return true;
}

ProgramResult buildProgram(const frontend::ShaderSource& vertex, const frontend::ShaderSource& fragment,
                           const frontend::CompileOptions& options) {
  ProgramResult result;
  ShaderProgram p;
  p.vertexShader = frontend::compileShader(vertex, options);
  p.fragmentShader = frontend::compileShader(fragment, options);
  auto append = [&](const std::vector<frontend::Diagnostic>& ds) {
    result.diagnostics.insert(result.diagnostics.end(), ds.begin(), ds.end());
  };
  append(p.vertexShader.diagnostics);
  append(p.fragmentShader.diagnostics);
  if (!p.vertexShader.ok || !p.fragmentShader.ok) return result;
  shareUniformInitializers(p.vertexShader.reflection, p.fragmentShader.reflection);
  p.link = frontend::linkStages(p.vertexShader, p.fragmentShader);
  append(p.link.diagnostics);
  if (!p.link.ok) return result;
  bool decoded = decodeShader(p.vertexShader, p.vertex, result.diagnostics);
  decoded = decodeShader(p.fragmentShader, p.fragment, result.diagnostics) && decoded;
  if (!decoded) return result;
  result.program = std::move(p);
  return result;
}

}  // namespace pipette::pipeline
