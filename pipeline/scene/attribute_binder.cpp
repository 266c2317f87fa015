// Attribute names are matched after dropping the usual prefixes (a, a_, in, in_, i, v, attr,
// vertex) and lower-casing, so aTexCoord, a_texcoord, inTexCoord and texcoord all mean the same
// stream. Streams carry the mesh's natural component count; GL fills the rest from (0, 0, 0, 1).
#include "pipeline/scene/attribute_binder.hpp"

#include <array>
#include <cctype>
#include <string>

#include "frontend/source_text.hpp"


namespace pipette::pipeline {

namespace fe = pipette::frontend;

const char* meshAttributeName(MeshAttribute a) {
  switch (a) {
    case MeshAttribute::Position: return "position";
    case MeshAttribute::Normal: return "normal";
    case MeshAttribute::Color: return "colour";
    case MeshAttribute::TexCoord: return "texcoord";
    case MeshAttribute::Tangent: return "tangent";
    case MeshAttribute::None: break;
  }
  return "none";
}

namespace {

std::string lowered(std::string_view s) {
  std::string out;
  for (char c : s)
    if (c != '_') out += char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// "aPosition" -> "Position", "a_position" -> "position", "inNormal" -> "Normal"; a name that
// is only a prefix ("a") stays as it is.
std::string_view withoutPrefix(std::string_view name) {
  static constexpr std::array<std::string_view, 6> kSnake = {"a_", "in_", "attr_", "vertex_", "i_", "v_"};
  for (std::string_view p : kSnake)
    if (name.size() > p.size() && name.starts_with(p)) return name.substr(p.size());
  static constexpr std::array<std::string_view, 6> kCamel = {"attr", "vertex", "in", "a", "i", "v"};
  for (std::string_view p : kCamel)
    if (name.size() > p.size() && name.starts_with(p) && std::isupper(static_cast<unsigned char>(name[p.size()])))
      return name.substr(p.size());
  return name;
}

MeshAttribute classify(const std::string& n) {
  for (std::string_view s : {"position", "positions", "pos", "vertex", "vertexposition", "xyz"})
    if (n == s) return MeshAttribute::Position;
  for (std::string_view s : {"normal", "normals", "norm", "vertexnormal"})
    if (n == s) return MeshAttribute::Normal;
  for (std::string_view s : {"color", "colour", "colors", "colours", "col", "vertexcolor", "vertexcolour"})
    if (n == s) return MeshAttribute::Color;
  for (std::string_view s : {"texcoord", "texcoords", "texcoord0", "uv", "uvs", "uv0", "st", "tex", "texcoordinate",
                             "texturecoord", "texturecoords", "texturecoordinate"})
    if (n == s) return MeshAttribute::TexCoord;
  for (std::string_view s : {"tangent", "tangents"})
    if (n == s) return MeshAttribute::Tangent;
  return MeshAttribute::None;
}

MeshAttribute legacyAttribute(std::string_view spirvName) {
  if (spirvName == "pipette_Vertex") return MeshAttribute::Position;
  if (spirvName == "pipette_Normal") return MeshAttribute::Normal;
  if (spirvName == "pipette_Color") return MeshAttribute::Color;
  if (spirvName == "pipette_MultiTexCoord0") return MeshAttribute::TexCoord;
  return MeshAttribute::None;
}

AttributeStream makeStream(const fe::StageVariable& input, MeshAttribute a, const Mesh& mesh) {
  AttributeStream s;
  s.name = input.name;
  s.location = input.location;
  s.components = a == MeshAttribute::TexCoord ? 2 : a == MeshAttribute::Color || a == MeshAttribute::Tangent ? 4 : 3;
  s.floats.reserve(mesh.vertices.size() * s.components);
  for (const MeshVertex& v : mesh.vertices) {
    const float* p = a == MeshAttribute::Position ? &v.position.x
                     : a == MeshAttribute::Normal ? &v.normal.x
                     : a == MeshAttribute::Color  ? &v.color.x
                     : a == MeshAttribute::TexCoord ? &v.texcoord.x
                                                    : &v.tangent.x;
    s.floats.insert(s.floats.end(), p, p + s.components);
  }
  return s;
}

fe::Diagnostic unfedWarning(const fe::CompiledShader& shader, const fe::StageVariable& input, const std::string& why) {
  fe::Diagnostic d;
  d.severity = fe::Severity::Warning;
  d.file = shader.path;
  d.line = input.declarationLine;
  d.column = input.declarationColumn;
  d.sourceLineText = std::string(fe::SourceText(shader.sourceText).line(d.line));
  d.message = "vertex input '" + input.displayName + "' is not fed by pipette render, so it reads (0, 0, 0, 1): " + why;
  return d;
}

}  // namespace

MeshAttribute attributeForName(std::string_view name) {
  if (MeshAttribute a = legacyAttribute(name); a != MeshAttribute::None) return a;
  if (MeshAttribute a = classify(lowered(name)); a != MeshAttribute::None) return a;
  return classify(lowered(withoutPrefix(name)));
}

std::vector<AttributeStream> bindMeshAttributes(const fe::CompiledShader& vertexShader, const Mesh& mesh,
                                                std::vector<fe::Diagnostic>& diagnostics) {
  std::vector<AttributeStream> streams;
  for (const fe::StageVariable& input : vertexShader.reflection.inputs) {
    if (!input.builtIn.empty()) continue;
    MeshAttribute a = attributeForName(input.name);
    // Locations 0..4 in the lecture's order, but only when the student chose them: an
    // auto-assigned location says nothing about what the input means.
    if (a == MeshAttribute::None && input.explicitLocation && input.location >= 0 && input.location <= 4)
      a = static_cast<MeshAttribute>(input.location);
    if (a == MeshAttribute::None) {
      diagnostics.push_back(unfedWarning(vertexShader, input,
                                         "name it like aPosition, aNormal, aColor, aTexCoord or aTangent (a_position, "
                                         "inPosition, position... work too), or give it layout(location = 0..4) for "
                                         "position, normal, colour, texcoord, tangent"));
      continue;
    }
    if (input.scalarKind != fe::ScalarKind::Float) {
      diagnostics.push_back(unfedWarning(vertexShader, input, "the mesh's " + std::string(meshAttributeName(a)) +
                                                                  " is float, and the input is " + input.typeName));
      continue;
    }
    streams.push_back(makeStream(input, a, mesh));
  }
  return streams;
}

}  // namespace pipette::pipeline
