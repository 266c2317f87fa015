// Building each stage's unit from the file's sections, and the fixed-function shaders that
// stand in for a missing stage (GL 2.1 section 2.11-2.14 with lighting and texgen off:
// position = MVP * vertex, colours passed through, texture coordinates by the texture matrix).
#include "pipeline/shader_test/shader_sources.hpp"

namespace pipette::shader_test {

namespace {

constexpr const char* kPassthroughVertex =
    "#if __VERSION__ >= 130\n"
    "in vec4 piglit_vertex;\n"
    "#else\n"
    "attribute vec4 piglit_vertex;\n"
    "#endif\n"
    "void main() { gl_Position = piglit_vertex; }\n";

constexpr const char* kFixedFunctionFragment =
    "#version 110\n"
    "void main() { gl_FragColor = gl_Color; }\n";

std::string fixedFunctionVertex(const std::string& fragmentText) {
  std::string s =
      "#version 110\n"
      "void main() {\n"
      "  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n"
      "  gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex;\n"
      "  gl_FrontColor = gl_Color;\n"
      "  gl_BackColor = gl_Color;\n"
      "  gl_FrontSecondaryColor = gl_SecondaryColor;\n"
      "  gl_BackSecondaryColor = gl_SecondaryColor;\n";
  if (fragmentText.find("gl_TexCoord") != std::string::npos)
    for (int i = 0; i < 8; ++i) {
      std::string n = std::to_string(i);
      s += "  gl_TexCoord[" + n + "] = gl_TextureMatrix[" + n + "] * gl_MultiTexCoord" + n + ";\n";
    }
  if (fragmentText.find("gl_FogFragCoord") != std::string::npos)
    s += "  gl_FogFragCoord = abs((gl_ModelViewMatrix * gl_Vertex).z);\n";
  return s + "}\n";
}

std::string versionLine(const ShaderTestFile& file) {
  int v = file.glslVersion();
  return "#version " + std::to_string(v) + (file.glslEs() && v != 100 ? " es" : "") + "\n";
}

// Later sections of a stage join the first; their own #version lines become comments so the
// unit has one (piglit links them as separate compilation units).
std::string withoutVersion(const std::string& text) {
  std::string out = text;
  size_t at = out.find("#version");
  if (at != std::string::npos) out.replace(at, 2, "//");
  return out;
}

int countLines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

std::string unitPath(const std::string& testPath, frontend::ShaderStage kind) {
  return testPath + (kind == frontend::ShaderStage::Vertex ? " [vertex shader]" : " [fragment shader]");
}

StageSource buildStage(const ShaderTestFile& file, ShaderSection::Stage stage, frontend::ShaderStage kind) {
  StageSource out;
  out.source.path = unitPath(file.path, kind);
  out.source.stage = kind;
  int unitLine = 1;
  for (const ShaderSection& section : file.shaders) {
    if (section.stage != stage) continue;
    std::string text = section.passthrough ? std::string(kPassthroughVertex) : section.source;
    bool first = out.source.text.empty();
    if (first && text.find("#version ") == std::string::npos) {
      out.source.text += versionLine(file);  // shader_runner's, named after the section header
      out.spans.push_back({unitLine++, section.firstLine - 1, {}});
    } else if (!first) {
      text = withoutVersion(text);
    }
    out.spans.push_back({unitLine, section.passthrough ? section.firstLine - 1 : section.firstLine, section.sourceFile});
    if (!text.empty() && text.back() != '\n') text += '\n';
    out.source.text += text;
    unitLine += countLines(text);
  }
  return out;
}

}  // namespace

int StageSource::fileLineOf(int unitLine) const {
  const Span* best = nullptr;
  for (const Span& s : spans)
    if (s.unitLine <= unitLine) best = &s;
  if (!best) return 0;
  return best->fileLine == 0 ? 0 : best->fileLine + (unitLine - best->unitLine);
}

const std::string& StageSource::fileOf(int unitLine, const std::string& testPath) const {
  const Span* best = nullptr;
  for (const Span& s : spans)
    if (s.unitLine <= unitLine) best = &s;
  return best && !best->file.empty() ? best->file : testPath;
}

ProgramSources assembleSources(const ShaderTestFile& file) {
  ProgramSources p;
  p.vertex = buildStage(file, ShaderSection::Stage::Vertex, frontend::ShaderStage::Vertex);
  p.fragment = buildStage(file, ShaderSection::Stage::Fragment, frontend::ShaderStage::Fragment);
  if (p.fragment.source.text.empty()) {
    p.fragment.source.text = kFixedFunctionFragment;
    p.fragment.generated = true;
  }
  if (p.vertex.source.text.empty()) {
    p.vertex.source.text = fixedFunctionVertex(p.fragment.source.text);
    p.vertex.generated = true;
  }
  return p;
}

void mapDiagnostics(const StageSource& stage, const std::string& testPath,
                    std::vector<frontend::Diagnostic>& diagnostics) {
  for (frontend::Diagnostic& d : diagnostics) {
    if (d.file != stage.source.path) continue;
    d.file = stage.generated ? testPath + " (Pipette's fixed-function " +
                                   (stage.source.stage == frontend::ShaderStage::Vertex ? "vertex" : "fragment") +
                                   " shader)"
                             : stage.fileOf(d.line, testPath);
    if (!stage.generated && d.line > 0) d.line = stage.fileLineOf(d.line);
  }
}

}  // namespace pipette::shader_test
