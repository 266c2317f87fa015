// Requirement checks. The limits are GL 4.5's (compatibility profile) or, where Pipette has
// no fixed bound (uniform storage is plain bytes), the generous values llvmpipe reports.
#include "pipeline/shader_test/requirements.hpp"

#include <cmath>
#include <cstdio>

namespace pipette::shader_test {

namespace {

constexpr int kGlslVersion = 460;  // highest desktop GLSL the frontend compiles
constexpr int kGlVersion = 45;     // GL version whose limits Pipette reports
// OpenGL ES: the frontend compiles GLSL ES 1.00 and 3.00 (precision qualifiers accepted,
// arithmetic at full 32-bit precision as llvmpipe does), and the runner draws an ES file the
// way shader_runner does on an ES context (generic attributes, no fixed function). ES 3.1 and
// 3.2 are not offered: what they add (compute, storage buffers, atomic counters, images,
// geometry and tessellation) Pipette does not run, so their tests skip with that reason
// rather than fail on it.
constexpr int kGlslEsVersion = 300;
constexpr int kGlEsVersion = 30;
constexpr const char* kNoEs31 = " (no ES 3.1 compute, storage buffers, atomic counters or images)";

struct Limit {
  const char* name;
  double value;
};

constexpr Limit kLimits[] = {
    {"GL_MAX_VARYING_COMPONENTS", 60},  // glslang's gl_MaxVaryingComponents agrees
    {"GL_MAX_VARYING_FLOATS", 64},
    {"GL_MAX_VARYING_VECTORS", 15},
    {"GL_MAX_VERTEX_UNIFORM_COMPONENTS", 16384},
    {"GL_MAX_FRAGMENT_UNIFORM_COMPONENTS", 16384},
    {"GL_MAX_VERTEX_UNIFORM_VECTORS", 4096},
    {"GL_MAX_FRAGMENT_UNIFORM_VECTORS", 4096},
    {"GL_MAX_VERTEX_ATTRIBS", 16},
    {"GL_MAX_VERTEX_OUTPUT_COMPONENTS", 64},
    {"GL_MAX_FRAGMENT_INPUT_COMPONENTS", 128},
    {"GL_MAX_CLIP_PLANES", 8},
    {"GL_MAX_CLIP_DISTANCES", 8},
    {"GL_MAX_TEXTURE_IMAGE_UNITS", 16},
    {"GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS", 16},
    {"GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS", 32},
    {"GL_MAX_TEXTURE_COORDS", 8},
    {"GL_MAX_DRAW_BUFFERS", 8},
    {"GL_MAX_UNIFORM_BLOCK_SIZE", 16384},
    {"GL_MAX_VERTEX_UNIFORM_BLOCKS", 14},
    {"GL_MAX_FRAGMENT_UNIFORM_BLOCKS", 14},
};

bool compareValues(double have, const std::string& op, double want) {
  if (op == ">=") return have >= want;
  if (op == ">") return have > want;
  if (op == "<=") return have <= want;
  if (op == "<") return have < want;
  if (op == "==") return have == want;
  if (op == "!=") return have != want;
  return false;
}

// Extensions whose GLSL the frontend compiles and Pipette runs, at every #version they apply to
// (each has piglit files in suiteA or suiteB that pass; README "Extensions"):
//   GL_ARB_shader_bit_encoding, GL_ARB_shading_language_packing: built-in functions (core 3.30 / 4.20).
//   GL_ARB_derivative_control: dFdxFine, dFdyCoarse, fwidthFine, ... (ops_derivative.cpp).
//   GL_ARB_texture_query_lod: textureQueryLOD (texture.hpp's level-of-detail query).
//   GL_ARB_texture_rg: RED/RG formats, for shaders only DEPTH_TEXTURE_MODE RED (texture.hpp).
//   GL_EXT_shader_integer_mix: mix() choosing ints, uints and bools by a bool.
//   GL_MESA_shader_integer_functions: ARB_gpu_shader5's integer functions (bitfieldExtract,
//     findMSB, uaddCarry, umulExtended, frexp, ...; ops_logic.cpp, ops_arithmetic.cpp,
//     ext_glsl_std450.cpp). Not yet in full below GLSL 4.00: its calls do not fold to constants
//     and its implicit int-to-uint conversions are missing (8 suiteB expectations say so).
// Under an #version older than glslang offers a function at, extension_prototypes.cpp lets the
// as-written check see it.
constexpr const char* kExtensions[] = {
    "GL_ARB_derivative_control",
    "GL_ARB_shader_bit_encoding",
    "GL_ARB_shading_language_packing",
    "GL_ARB_texture_query_lod",
    "GL_ARB_texture_rg",
    "GL_EXT_shader_integer_mix",
    "GL_MESA_shader_integer_functions",
};

bool supportsExtension(const std::string& name) {
  for (const char* e : kExtensions)
    if (name == e) return true;
  return false;
}

std::string at(const Requirement& r) { return "line " + std::to_string(r.line) + ": "; }

std::string versionText(double v, int scale) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, scale == 100 ? "%.2f" : "%.1f", v);
  return buffer;
}

std::optional<std::string> checkOne(const Requirement& r) {
  using K = Requirement::Kind;
  switch (r.kind) {
    case K::GlslEsVersion: {
      int want = static_cast<int>(std::lround(r.value * 100));
      if (compareValues(kGlslEsVersion, r.comparison, want)) return std::nullopt;
      return at(r) + "requires GLSL ES " + r.comparison + " " + versionText(r.value, 100) +
             "; Pipette has GLSL ES 3.00" + kNoEs31;
    }
    case K::GlEsVersion: {
      int want = static_cast<int>(std::lround(r.value * 10));
      if (compareValues(kGlEsVersion, r.comparison, want)) return std::nullopt;
      return at(r) + "requires OpenGL ES " + r.comparison + " " + versionText(r.value, 10) +
             "; Pipette offers OpenGL ES 3.0" + kNoEs31;
    }
    case K::GlslVersion: {
      int want = static_cast<int>(std::lround(r.value * 100));
      if (compareValues(kGlslVersion, r.comparison, want)) return std::nullopt;
      return at(r) + "requires GLSL " + r.comparison + " " + versionText(r.value, 100) + "; Pipette has GLSL 4.60";
    }
    case K::GlVersion: {
      int want = static_cast<int>(std::lround(r.value * 10));
      if (compareValues(kGlVersion, r.comparison, want)) return std::nullopt;
      return at(r) + "requires GL " + r.comparison + " " + versionText(r.value, 10) + "; Pipette offers GL 4.5";
    }
    case K::Limit: {
      std::optional<double> have = pipetteLimit(r.name);
      if (!have) return at(r) + "requires " + r.name + ", a limit Pipette does not report";
      if (compareValues(*have, r.comparison, r.value)) return std::nullopt;
      char buffer[160];
      std::snprintf(buffer, sizeof buffer, "requires %s %s %g; Pipette's is %g", r.name.c_str(),
                    r.comparison.c_str(), r.value, *have);
      return at(r) + buffer;
    }
    case K::Extension: {
      const bool negated = !r.name.empty() && r.name[0] == '!';
      const std::string name = negated ? r.name.substr(1) : r.name;
      if (supportsExtension(name) != negated) return std::nullopt;
      if (negated) return at(r) + "requires that " + name + " be absent; Pipette implements it";
      return at(r) + "requires " + name + ", which Pipette does not implement";
    }
    default:
      if (r.text.rfind("SPIRV ONLY", 0) == 0) return at(r) + "the test runs only as SPIR-V (shader_runner -spirv)";
      return std::nullopt;  // SIZE, rlimit, SPIRV YES, and lines piglit itself ignores
  }
}

}  // namespace

std::optional<double> pipetteLimit(const std::string& name) {
  for (const Limit& l : kLimits)
    if (name == l.name) return l.value;
  return std::nullopt;
}

std::optional<std::string> unmetRequirement(const ShaderTestFile& file) {
  for (const Requirement& r : file.requirements)
    if (auto reason = checkOne(r)) return reason;
  for (const UnsupportedSection& s : file.unsupportedSections)
    return "line " + std::to_string(s.line) + ": [" + s.name +
           "]: Pipette runs GLSL vertex and fragment shaders only (no geometry, tessellation or compute "
           "stages, ARB assembly programs or SPIR-V)";
  return std::nullopt;
}

WindowSize windowSize(const ShaderTestFile& file) {
  WindowSize size;
  for (const Requirement& r : file.requirements)
    if (r.kind == Requirement::Kind::Size && r.width > 0 && r.height > 0) size = {r.width, r.height};
  return size;
}

}  // namespace pipette::shader_test
