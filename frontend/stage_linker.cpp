// Link rules (GLSL 1.10-4.20 and ES 3.0): a statically used fragment input needs a vertex
// output with the same name, or the same explicit location; types must match exactly, and so
// must the interpolation qualifier (flat/smooth/noperspective). Legacy gl_Color and
// gl_SecondaryColor read gl_FrontColor/gl_BackColor (front/back chosen by facing). A uniform in
// both stages has one type; in GLSL ES, one precision.
#include "frontend/stage_linker.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "frontend/closest_name.hpp"
#include "frontend/glsl_tokens.hpp"
#include "frontend/legacy_builtins.hpp"
#include "frontend/source_text.hpp"
#include "frontend/version_directive.hpp"

namespace pipette::frontend {

namespace {

Diagnostic at(const CompiledShader& shader, const StageVariable* v, Severity severity, std::string message) {
  Diagnostic d{severity, shader.path, 0, 0, std::move(message), ""};
  if (v && v->declarationLine > 0) {
    SourceText text(shader.sourceText);
    d.line = v->declarationLine, d.column = v->declarationColumn;
    d.sourceLineText = std::string(text.line(d.line));
  }
  return d;
}

const StageVariable* findOutput(const CompiledShader& vs, const StageVariable& in) {
  for (const StageVariable& out : vs.reflection.outputs) {
    if (!out.builtIn.empty()) continue;
    if (out.name == in.name) return &out;
    if (in.explicitLocation && out.explicitLocation && out.location == in.location && out.component == in.component)
      return &out;
  }
  return nullptr;
}

const StageVariable* outputNamed(const CompiledShader& vs, std::string_view name) {
  for (const StageVariable& out : vs.reflection.outputs)
    if (out.name == name) return &out;
  return nullptr;
}

// The interpolation qualifier as written: none, smooth, flat or noperspective. For the legacy
// colours "none" differs from "smooth" (none follows glShadeModel).
std::string writtenQualifier(const StageVariable& v) {
  return v.explicitInterpolation ? interpolationName(v.interpolation) : "unqualified";
}

// GLSL 1.30 4.3.7: gl_Color's qualifier must be the one of each of gl_FrontColor and
// gl_BackColor the vertex shader writes (and likewise for the secondary colours), as Mesa
// checks when both are used.
void checkLegacyColorQualifier(const CompiledShader& vs, const CompiledShader& fs, const StageVariable& out,
                               const StageVariable& in, LinkResult& r) {
  if (writtenQualifier(out) == writtenQualifier(in)) return;
  r.diagnostics.push_back(at(fs, &in, Severity::Error,
                             "'" + in.displayName + "' is " + writtenQualifier(in) + " here but '" + out.displayName +
                                 "' is " + writtenQualifier(out) +
                                 " in the vertex shader; the interpolation qualifiers must match"));
  r.diagnostics.push_back(at(vs, &out, Severity::Note, "'" + out.displayName + "' is declared here"));
}

// gl_Color / gl_SecondaryColor in the fragment shader: fed by the front and back colours.
bool linkLegacyColor(const CompiledShader& vs, const CompiledShader& fs, const StageVariable& in, LinkResult& r) {
  bool secondary = in.name == "pipette_SecondaryColor";
  if (in.name != "pipette_Color" && !secondary) return false;
  const StageVariable* front = outputNamed(vs, secondary ? "pipette_FrontSecondaryColor" : "pipette_FrontColor");
  const StageVariable* back = outputNamed(vs, secondary ? "pipette_BackSecondaryColor" : "pipette_BackColor");
  if (!front && !back) {
    r.diagnostics.push_back(at(fs, &in, Severity::Warning,
                               "'" + in.displayName + "' is read, but the vertex shader '" + vs.path + "' writes neither " +
                                   (secondary ? "gl_FrontSecondaryColor nor gl_BackSecondaryColor" : "gl_FrontColor nor gl_BackColor") +
                                   "; its value is undefined"));
    return true;
  }
  if (in.used) {
    for (const StageVariable* out : {front, back})
      if (out && out->used) checkLegacyColorQualifier(vs, fs, *out, in, r);
  }
  VaryingLink link{in.name, front ? front->name : back->name, front && back ? back->name : "",
                   in.location, front ? front->location : back->location, front && back ? back->location : -1, 1};
  link.explicitInterpolation = in.explicitInterpolation || (front && front->explicitInterpolation) ||
                               (back && back->explicitInterpolation);
  r.varyings.push_back(link);
  return true;
}

// Legacy arrays (gl_TexCoord) and gl_ClipDistance may differ in size between the stages.
bool sameType(const StageVariable& a, const StageVariable& b) {
  if (a.typeName == b.typeName) return true;
  return a.legacy && b.legacy && a.scalarKind == b.scalarKind && a.componentCount == b.componentCount;
}

void checkPair(const CompiledShader& vs, const CompiledShader& fs, const StageVariable& out, const StageVariable& in,
               LinkResult& r) {
  if (!sameType(out, in)) {
    r.diagnostics.push_back(at(fs, &in, Severity::Error,
                               "'" + in.displayName + "' is " + in.typeName + " here but " + out.typeName +
                                   " in the vertex shader; the types of a varying must match"));
    r.diagnostics.push_back(at(vs, &out, Severity::Note, "'" + out.displayName + "' is declared " + out.typeName + " here"));
  }
  if (out.interpolation != in.interpolation) {
    r.diagnostics.push_back(at(fs, &in, Severity::Error,
                               "'" + in.displayName + "' is " + interpolationName(in.interpolation) +
                                   " here but " + interpolationName(out.interpolation) +
                                   " in the vertex shader; the interpolation qualifiers must match"));
    r.diagnostics.push_back(at(vs, &out, Severity::Note,
                               "'" + out.displayName + "' is declared " + interpolationName(out.interpolation) + " here"));
  }
}

void reportUnwritten(const CompiledShader& vs, const CompiledShader& fs, const StageVariable& in, LinkResult& r) {
  r.diagnostics.push_back(at(fs, &in, Severity::Error, "'" + in.displayName + "' is not written by the vertex shader"));
  std::vector<std::string> names;
  for (const StageVariable& out : vs.reflection.outputs)
    if (out.builtIn.empty()) names.push_back(out.displayName);
  std::string closest = closestName(in.displayName, names);
  for (const StageVariable& out : vs.reflection.outputs) {
    if (closest.empty() || out.displayName != closest) continue;
    r.diagnostics.push_back(at(vs, &out, Severity::Note,
                               "the vertex shader has an output '" + out.displayName + "'; did you mean '" +
                                   out.displayName + "'?"));
    return;
  }
  // Point at the vertex shader's main(), where the output would be written.
  Diagnostic note{Severity::Note, vs.path, 0, 0,
                  "the vertex shader declares no output '" + in.displayName + "'; declare 'out " + in.typeName + " " +
                      in.displayName + ";' and write it in main()",
                  ""};
  SourceText text(vs.sourceText);
  if (size_t offset = findIdentifier(text.text(), "main"); offset != std::string_view::npos) {
    SourcePosition p = text.positionOf(offset);
    note.line = p.line, note.column = p.column, note.sourceLineText = std::string(text.line(p.line));
  }
  r.diagnostics.push_back(note);
}

// The block name of a user interface block member ("Blk" of "Blk[1].x"), else empty.
std::string blockOf(const StageVariable& v) {
  if (v.memberIndex < 0 || !v.builtIn.empty()) return "";
  return v.name.substr(0, v.name.find_first_of(".["));
}

// GLSL 1.50 4.3.7: blocks of one name in both stages must have the same members, in the same
// order, of the same types (used or not).
void checkBlocks(const CompiledShader& vs, const CompiledShader& fs, LinkResult& r) {
  auto members = [](const CompiledShader& s, const std::string& block) {
    std::vector<const StageVariable*> list;
    for (const StageVariable& v : s.stage == ShaderStage::Vertex ? s.reflection.outputs : s.reflection.inputs)
      if (blockOf(v) == block) list.push_back(&v);
    return list;
  };
  std::vector<std::string> seen;
  for (const StageVariable& in : fs.reflection.inputs) {
    std::string block = blockOf(in);
    if (block.empty() || std::find(seen.begin(), seen.end(), block) != seen.end()) continue;
    seen.push_back(block);
    std::vector<const StageVariable*> a = members(vs, block), b = members(fs, block);
    if (a.empty()) continue;  // an unwritten member is reported where it is read
    bool same = a.size() == b.size();
    for (size_t i = 0; same && i < a.size(); ++i) same = a[i]->name == b[i]->name && a[i]->typeName == b[i]->typeName;
    if (same) continue;
    r.diagnostics.push_back(at(fs, &in, Severity::Error,
                               "interface block '" + block + "' has different members here than in the vertex shader; "
                               "a block's members must match in name, type and order"));
  }
}

// GLSL ES 1.00 4.5.3 / 3.00 4.5.2: a uniform declared in both shaders must have the same
// precision in both. As Mesa (and so llvmpipe) applies it: in ES 1.00 only when both stages
// use it, from ES 3.00 on always. Defaults count (a vertex shader's int is highp, a fragment
// shader's mediump). SPIR-V tells highp from mediump/lowp only, so lowp against mediump
// passes.
void checkUniformPrecision(const CompiledShader& vs, const CompiledShader& fs, const std::set<std::string>& mismatched,
                           LinkResult& r) {
  if (!vs.es || !fs.es) return;
  const bool es100 = findVersionDirective(SourceText(vs.sourceText)).number == 100 ||
                     findVersionDirective(SourceText(fs.sourceText)).number == 100;
  for (const UniformVariable& f : fs.reflection.uniforms)
    for (const UniformVariable& v : vs.reflection.uniforms) {
      if (v.name != f.name || v.blockName != f.blockName || v.relaxedPrecision == f.relaxedPrecision) continue;
      if (mismatched.count(f.name.substr(0, f.name.find_first_of(".[")))) continue;  // reported as a type mismatch
      if (es100 && !(v.used && f.used)) continue;
      auto precision = [](const UniformVariable& u) { return u.relaxedPrecision ? "mediump or lowp" : "highp"; };
      Diagnostic d{Severity::Error, fs.path, 0, 0,
                   "uniform '" + f.displayName + "' is " + precision(f) + " in the fragment shader but " +
                       precision(v) + " in the vertex shader '" + vs.path +
                       "'; a uniform's precision must be the same in both (GLSL ES 4.5)",
                   ""};
      SourceText text(fs.sourceText);  // point at its first mention, the declaration
      const std::string root = f.name.substr(0, f.name.find_first_of(".["));
      if (size_t at = findIdentifier(text.text(), root); at != std::string_view::npos) {
        SourcePosition p = text.positionOf(at);
        d.line = p.line, d.column = p.column, d.sourceLineText = std::string(text.line(p.line));
      }
      r.diagnostics.push_back(d);
    }
}

// --- uniforms declared in both stages ------------------------------------------------------

// The default block's uniforms and the samplers, by the name the student declared ("light" for
// "light.position"): each leaf as "path type[size]", in a fixed order.
std::map<std::string, std::vector<std::string>> uniformShapes(const Reflection& r) {
  std::map<std::string, std::vector<std::string>> shapes;
  auto add = [&](const std::string& name, const std::string& type, int arraySize) {
    std::string leaf = name + " " + type + (arraySize > 0 ? "[" + std::to_string(arraySize) + "]" : "");
    shapes[name.substr(0, name.find_first_of(".["))].push_back(leaf);
  };
  for (const UniformVariable& u : r.uniforms)
    if (u.blockName == "gl_DefaultUniformBlock") add(u.name, u.typeName, u.arraySize);
  for (const SamplerBinding& s : r.samplers) add(s.name, s.typeName, s.arraySize);
  for (auto& [root, leaves] : shapes) std::sort(leaves.begin(), leaves.end());
  return shapes;
}

// The type of a root as written when it is one leaf ("vec3", "sampler2D[4]"), else "a struct".
std::string describeShape(const std::vector<std::string>& leaves) {
  if (leaves.size() == 1 && leaves[0].find_first_of(".[") > leaves[0].find(' ')) return leaves[0].substr(leaves[0].find(' ') + 1);
  return "a struct";
}

// Where `uniform ... name` is declared: the first mention of the name in a statement with `uniform`.
Diagnostic atUniformDeclaration(const CompiledShader& shader, const std::string& name, Severity severity,
                                std::string message) {
  Diagnostic d{severity, shader.path, 0, 0, std::move(message), ""};
  SourceText text(shader.sourceText);
  std::vector<GlslToken> tokens = tokenizeGlsl(text.text());
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i].text != name) continue;
    bool uniform = false;
    for (size_t k = i; k-- > 0 && tokens[k].text != ";" && tokens[k].text != "}" && tokens[k].text != "{";)
      uniform = uniform || tokens[k].text == "uniform";
    if (!uniform) continue;
    SourcePosition p = text.positionOf(tokens[i].offset);
    d.line = p.line, d.column = p.column, d.sourceLineText = std::string(text.line(p.line));
    break;
  }
  return d;
}

// GLSL 4.60 section 4.3.5 (and every version before): a uniform of one name in two stages of a
// program is one uniform, so its type, struct members included, must be the same in both.
// Returns the names reported.
std::set<std::string> checkUniformTypes(const CompiledShader& vs, const CompiledShader& fs, LinkResult& r) {
  std::set<std::string> mismatched;
  std::map<std::string, std::vector<std::string>> inVertex = uniformShapes(vs.reflection);
  for (const auto& [name, leaves] : uniformShapes(fs.reflection)) {
    auto other = inVertex.find(name);
    if (other == inVertex.end() || other->second == leaves) continue;
    mismatched.insert(name);
    std::string display = legacyDisplayName(name), here = describeShape(leaves), there = describeShape(other->second);
    std::string types = here != there ? " is " + here + " here but " + there + " in the vertex shader"
                                      : " has other members here than in the vertex shader";
    r.diagnostics.push_back(atUniformDeclaration(fs, name, Severity::Error,
                                                 "uniform '" + display + "'" + types +
                                                     "; a uniform declared in both shaders must have the same type"));
    r.diagnostics.push_back(atUniformDeclaration(vs, name, Severity::Note,
                                                 "'" + display + "' is declared " + (here != there ? there + " " : "") + "here"));
  }
  return mismatched;
}

}  // namespace

LinkResult linkStages(const CompiledShader& vs, const CompiledShader& fs) {
  LinkResult r;
  for (const StageVariable& in : fs.reflection.inputs) {
    if (!in.builtIn.empty() || linkLegacyColor(vs, fs, in, r)) continue;
    const StageVariable* out = findOutput(vs, in);
    if (!out) {
      if (in.used) reportUnwritten(vs, fs, in, r);
      continue;
    }
    checkPair(vs, fs, *out, in, r);
    VaryingLink link{in.name, out->name, "", in.location, out->location, -1, in.locationCount,
                     in.explicitInterpolation || out->explicitInterpolation};
    link.blockMember = !blockOf(in).empty();
    link.memberInterpolation = in.interpolation;
    r.varyings.push_back(link);
  }
  checkBlocks(vs, fs, r);
  std::set<std::string> mismatched = checkUniformTypes(vs, fs, r);
  checkUniformPrecision(vs, fs, mismatched, r);
  r.ok = !hasErrors(r.diagnostics);
  return r;
}

}  // namespace pipette::frontend
