// The feature table (glslang's names for version-gated features, with the GLSL and GLSL ES
// versions that bring them, from the specifications' "changes" sections), the keyword lookup,
// and the probe of later versions' built-in functions.
#include "frontend/version_hints.hpp"

#include "frontend/builtin_functions.hpp"
#include "frontend/later_keywords.hpp"

#include <span>

namespace pipette::frontend {

namespace {

struct Feature {
  std::string_view glslang;  // as glslang quotes it in "not supported for this version"
  std::string_view name;     // as a student would say it
  int desktop, es;           // first versions that have it (0: none)
  std::string_view instead;  // what to write in the older versions, if anything
};

constexpr Feature kFeatures[] = {
    {"in for stage inputs", "global 'in' declarations", 130, 300, "'attribute' (vertex) or 'varying' (fragment)"},
    {"out for stage outputs", "global 'out' declarations", 130, 300, "'varying' or gl_FragColor"},
    {"%", "the '%' operator", 130, 300, "mod(a, b)"},
    {"bitwise and", "bit operations", 130, 300, ""},
    {"bitwise inclusive or", "bit operations", 130, 300, ""},
    {"bitwise exclusive or", "bit operations", 130, 300, ""},
    {"bitwise not", "bit operations", 130, 300, ""},
    {"bit shift left", "bit shifts", 130, 300, ""},
    {"bit shift right", "bit shifts", 130, 300, ""},
    {"arrayed constructor", "array constructors", 120, 300, "one assignment per element"},
    {".length", ".length()", 120, 300, ""},
    {"uniform block", "uniform blocks", 140, 300, "loose uniforms"},
    {"{ } style initializers", "{ }-initializers", 420, 0, "a constructor: float[2](1.0, 2.0)"},
    {"floating-point suffix", "float suffixes (1.0f)", 120, 300, "1.0"},
    {"binding", "layout(binding = N)", 420, 310, "nothing: set the sampler's texture unit with glUniform1i"},
    {"location qualifier on output", "layout(location) on this stage's outputs", 410, 310, ""},
    {"location qualifier on input", "layout(location) on this stage's inputs", 410, 310, ""},
    {"location", "layout(location = N)", 330, 300, ""},
    {"double", "double precision", 400, 0, "float"},
    {"constructing matrix from matrix", "matrices built from matrices", 120, 100, "mat3(m[0].xyz, m[1].xyz, m[2].xyz)"},
};

// "GLSL 4.10", "GLSL ES 3.00": a version, whatever the profile.
std::string versionName(int number, bool es) {
  VersionDirective v;
  v.number = number, v.es = es, v.profile = es ? "" : "compatibility";
  std::string name = dialectName(v);
  return es ? name : name.substr(0, name.find(" compatibility"));
}

}  // namespace

std::string featureHint(std::string_view glslangFeature, const VersionDirective& version, ShaderStage stage) {
  for (const Feature& f : kFeatures) {
    if (f.glslang != glslangFeature) continue;
    int desktop = f.desktop, es = f.es;
    // Inputs of vertex shaders and outputs of fragment shaders had locations from 3.30 / ES 3.00.
    bool attributeOrColor = (f.glslang == "location qualifier on input" && stage == ShaderStage::Vertex) ||
                            (f.glslang == "location qualifier on output" && stage == ShaderStage::Fragment);
    if (attributeOrColor) desktop = 330, es = 300;
    std::string since = versionName(desktop, false) + (es ? " (" + versionName(es, true) + ")" : "");
    std::string out = std::string(f.name) + " came with " + since + "; this shader is " + dialectName(version);
    if (!f.instead.empty()) out += " (write " + std::string(f.instead) + ")";
    return out;
  }
  return {};
}

std::string keywordHint(std::string_view word, const VersionDirective& version) {
  const LaterKeyword* k = findLaterKeyword(word);
  if (!k) return {};
  if (version.es) return version.number == 100 && k->esToo ? "'" + std::string(word) + "' is a keyword from GLSL ES 3.00 on" : "";
  if (k->desktopSince <= version.number) return {};
  return "'" + std::string(word) + "' is a keyword from " + versionName(k->desktopSince, false) + " on";
}

std::string laterFunctionHint(std::string_view name, const VersionDirective& version, ShaderStage stage) {
  static constexpr int kDesktop[] = {110, 120, 130, 140, 150, 330, 400, 410, 420, 430, 440, 450, 460};
  static constexpr int kEs[] = {100, 300, 310, 320};
  std::span<const int> versions = version.es ? std::span<const int>(kEs) : std::span<const int>(kDesktop);
  for (int number : versions) {
    if (number <= version.number) continue;
    VersionDirective later = version;
    later.number = number;
    // From 1.50 a later version keeps the shader's profile; an old shader is compatibility-like.
    std::string_view profile = version.profile.empty() && version.number < 150 ? "compatibility" : "";
    if (BuiltInFunctions(later, stage, profile).has(name))
      return "'" + std::string(name) + "' came with " + versionName(number, version.es);
  }
  return {};
}

std::string conversionHint(const VersionDirective& version, std::string_view literal) {
  std::string out = dialectName(version) + " converts no int to float by itself: ";
  return out + (literal.empty() ? "write 1.0 rather than 1, or float(i)" : "write " + std::string(literal) + ".0, not " + std::string(literal));
}

}  // namespace pipette::frontend
