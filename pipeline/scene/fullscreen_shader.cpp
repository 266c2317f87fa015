// The Shadertoy wrapper and the generated full-screen vertex shader. The wrapper adds exactly
// one line before the student's code, so mapping a diagnostic back is "minus one" below it.
#include "pipeline/scene/fullscreen_shader.hpp"

#include <algorithm>
#include <regex>

#include "frontend/source_text.hpp"
#include "pipeline/scene/attribute_binder.hpp"

namespace pipette::pipeline {

namespace fe = pipette::frontend;

namespace {

// The text with comments blanked (newlines kept), so searches see only code.
std::string withoutComments(std::string_view text) {
  std::string out(text);
  for (size_t i = 0; i + 1 < out.size(); ++i) {
    if (out[i] == '/' && out[i + 1] == '/') {
      for (; i < out.size() && out[i] != '\n'; ++i) out[i] = ' ';
    } else if (out[i] == '/' && out[i + 1] == '*') {
      size_t end = out.find("*/", i + 2);
      end = end == std::string::npos ? out.size() : end + 2;
      for (; i < end; ++i)
        if (out[i] != '\n') out[i] = ' ';
      --i;
    }
  }
  return out;
}

struct ShadertoyUniform {
  const char* type;
  const char* name;
};
constexpr ShadertoyUniform kShadertoyUniforms[] = {
    {"vec3", "iResolution"}, {"float", "iTime"},  {"float", "iTimeDelta"}, {"float", "iFrameRate"},
    {"int", "iFrame"},       {"vec4", "iMouse"},  {"vec4", "iDate"},       {"float", "iSampleRate"},
    {"sampler2D", "iChannel0"}, {"sampler2D", "iChannel1"}, {"sampler2D", "iChannel2"}, {"sampler2D", "iChannel3"},
};

bool declaresUniform(const std::string& code, const char* name) {
  return std::regex_search(code, std::regex(std::string("\\buniform\\b[^;]*\\b") + name + "\\b"));
}

// 1-based line of the #version directive, or 0.
int versionLine(const std::string& code) {
  fe::SourceText text(code);
  for (int line = 1; line <= text.lineCount(); ++line) {
    std::string_view l = text.line(line);
    size_t first = l.find_first_not_of(" \t");
    if (first == std::string_view::npos) continue;
    std::string_view rest = l.substr(first);
    return rest.starts_with("#") && rest.find("version") != std::string_view::npos ? line : 0;
  }
  return 0;
}

std::string prelude(const std::string& code) {
  std::string line = "precision highp float; precision highp int;";
  for (const ShadertoyUniform& u : kShadertoyUniforms)
    if (!declaresUniform(code, u.name)) line += std::string(" uniform ") + u.type + " " + u.name + ";";
  // Only when used: nothing feeds it unless a channel has an image.
  if (std::regex_search(code, std::regex("\\biChannelResolution\\b")) && !declaresUniform(code, "iChannelResolution"))
    line += " uniform vec3 iChannelResolution[4];";
  return line + " out vec4 pipette_fragColor;";
}

// Lines of `text` as the frontend counts them (CRLF as one break).
std::vector<std::string> splitLines(std::string_view text) {
  fe::SourceText source(text);
  std::vector<std::string> lines;
  for (int i = 1; i <= source.lineCount(); ++i) lines.emplace_back(source.line(i));
  return lines;
}

}  // namespace

bool isShadertoyShader(std::string_view text) {
  std::string code = withoutComments(text);
  return std::regex_search(code, std::regex("\\bmainImage\\s*\\(")) &&
         !std::regex_search(code, std::regex("\\bvoid\\s+main\\s*\\("));
}

WrappedFragmentShader wrapFragmentShader(const fe::ShaderSource& source) {
  WrappedFragmentShader w;
  w.source = source;
  w.studentText = source.text;
  std::vector<std::string> lines = splitLines(source.text);
  w.studentLines = int(lines.size());
  if (!isShadertoyShader(source.text)) return w;
  w.shadertoy = true;
  std::string code = withoutComments(fe::SourceText(source.text).text());
  int after = versionLine(code);  // the prelude goes right after #version (which must be first)
  w.preludeLine = after + 1;
  std::string text;
  for (int i = 0; i < int(lines.size()); ++i) {
    if (i == after) text += prelude(code) + "\n";
    text += lines[i] + "\n";
  }
  if (after >= int(lines.size())) text += prelude(code) + "\n";
  // The student's lines before the prelude keep their numbers, the ones after move down one;
  // pipette's main() after them maps to no student line.
  const uint32_t before = uint32_t(std::min(after, int(lines.size())));
  if (before > 0) w.source.sourceMap.addSegment(1, before, 1);
  if (uint32_t(lines.size()) > before) w.source.sourceMap.addSegment(before + 2, uint32_t(lines.size()) - before, before + 1);
  // Shadertoy shows the image opaque whatever alpha mainImage leaves, and a mainImage that
  // writes only .rgb leaves alpha undefined: start from opaque black and force alpha to 1.
  text += "void main() { vec4 pipette_color = vec4(0.0, 0.0, 0.0, 1.0); mainImage(pipette_color, gl_FragCoord.xy); "
          "pipette_fragColor = vec4(pipette_color.rgb, 1.0); }\n";
  w.source.text = text;
  return w;
}

void mapDiagnosticsToStudent(const WrappedFragmentShader& w, std::vector<fe::Diagnostic>& diagnostics) {
  if (!w.shadertoy) return;
  std::vector<std::string> lines = splitLines(w.studentText);
  std::string code = withoutComments(fe::SourceText(w.studentText).text());
  std::smatch m;
  int mainImageLine = 0;
  if (std::regex_search(code, m, std::regex("\\bmainImage\\s*\\(")))
    mainImageLine = 1 + int(std::count(code.begin(), code.begin() + m.position(0), '\n'));
  for (fe::Diagnostic& d : diagnostics) {
    if (d.line <= 0 || d.file != w.source.path) continue;
    const uint32_t student = w.source.sourceMap.toStudent(uint32_t(d.line));
    if (student == 0) {
      // In pipette's wrapper: the student's mainImage does not have Shadertoy's signature, or
      // the student declared one of the i* names as something else.
      d.message += " (in the Shadertoy wrapper pipette adds, which declares iResolution, iTime, iTimeDelta, "
                   "iFrameRate, iFrame, iMouse, iDate, iSampleRate and calls mainImage(out vec4, in vec2))";
      d.line = mainImageLine, d.column = 0;
    } else {
      d.line = int(student);
    }
    d.sourceLineText = d.line >= 1 && d.line <= int(lines.size()) ? lines[d.line - 1] : "";
  }
}

namespace {

// The value a generated output gets: by what its name says, sized to its type.
std::string outputValue(const fe::StageVariable& in) {
  int n = in.componentCount;
  if (in.columns != 1 || in.arraySize != 0 || in.scalarKind != fe::ScalarKind::Float) return in.typeName + "(0)";
  std::string uv = "pipette_uv", clip = "aPosition";
  auto sized = [n](const std::string& xy, const char* z, const char* w) {
    if (n == 1) return xy + ".x";
    if (n == 2) return xy;
    return "vec" + std::to_string(n) + "(" + xy + ", " + z + (n == 4 ? std::string(", ") + w : "") + ")";
  };
  switch (attributeForName(in.name)) {
    case MeshAttribute::TexCoord: return sized(uv, "0.0", "1.0");
    case MeshAttribute::Position: return sized(clip, "0.0", "1.0");
    case MeshAttribute::Color: return in.typeName + "(1.0)";
    case MeshAttribute::Normal: return n >= 3 ? sized("vec2(0.0)", "1.0", "0.0") : in.typeName + "(0.0)";
    default: break;
  }
  return in.typeName + "(0.0)";
}

}  // namespace

std::string fullscreenVertexShader(const fe::Reflection& fragment) {
  std::string decls, body;
  for (const fe::StageVariable& in : fragment.inputs) {
    if (!in.builtIn.empty()) continue;
    if (in.legacy) {  // gl_Color and gl_TexCoord[] in a legacy fragment shader
      if (in.displayName == "gl_Color") body += "  gl_FrontColor = vec4(1.0);\n";
      if (in.displayName.starts_with("gl_TexCoord")) body += "  gl_TexCoord[0] = vec4(pipette_uv, 0.0, 1.0);\n";
      continue;
    }
    std::string qualifier = in.interpolation == fe::Interpolation::Flat           ? "flat "
                            : in.interpolation == fe::Interpolation::NoPerspective ? "noperspective "
                                                                                   : "";
    std::string layout = in.explicitLocation ? "layout(location = " + std::to_string(in.location) + ") " : "";
    std::string type = in.typeName;
    decls += layout + qualifier + "out " + type + " " + in.name + ";\n";
    body += "  " + in.name + " = " + outputValue(in) + ";\n";
  }
  return "#version 330 core\n"
         "// Generated by pipette render for a fragment-only shader: a full-screen quad.\n"
         "layout(location = 0) in vec2 aPosition;  // clip space, the quad's corners at +-1\n" +
         decls +
         "void main() {\n"
         "  vec2 pipette_uv = aPosition * 0.5 + 0.5;\n" +
         body + "  gl_Position = vec4(aPosition, 0.0, 1.0);\n}\n";
}

Mesh makeFullscreenQuad() {
  Mesh m;
  const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const glm::vec2& c : corners) {
    MeshVertex v;
    v.position = {c, 0.0f};
    v.texcoord = c * 0.5f + 0.5f;
    v.tangent = {1, 0, 0, 1};
    m.vertices.push_back(v);
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

}  // namespace pipette::pipeline
