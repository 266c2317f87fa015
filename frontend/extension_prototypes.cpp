// The table of extension functions glslang 12 declares only from a later version than the one
// Mesa offers them at, and the scan of the student's #extension lines. Prototypes suffice: the
// as-written parse checks the student's calls against them and generates no code; the lowered
// parse, at GLSL 3.30 or later where glslang honours these extensions, emits the real built-ins.
// An `#extension` inside a disabled #if still counts here, but the lowered parse, which runs the
// preprocessor, then refuses the call, so nothing is accepted that the extension does not give.
#include "frontend/extension_prototypes.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

namespace pipette::frontend {

namespace {

struct ExtensionFunctions {
  const char* name;
  int fromVersion;        // the earliest desktop version Mesa offers the functions at
  int glslangVersion;     // the version glslang 12 declares them from under the #extension
  bool fragmentOnly;      // Mesa offers them to fragment shaders only
  bool unknownToGlslang;  // glslang refuses the #extension line itself, so neither parse sees it
  const char* prototypes;  // `@` stands for each of the types in `types` below, in turn, and
                           // `#` for the signed integer type of its size (int, ivec2, ...)
  std::vector<const char*> types;
};

// GL_ARB_shading_language_packing (its functions need uint, so GLSL 1.30).
// GL_ARB_derivative_control: fragment shaders, any version for Mesa, 4.00 for glslang (so the
// lowered parse is raised to 4.00 for it: loweringVersionForExtensions).
// GL_ARB_shader_bit_encoding, GL_ARB_texture_query_lod (GLSL 1.30: uint, the texture types).
// GL_MESA_shader_integer_functions: ARB_gpu_shader5's integer functions, from GLSL 1.10 (Mesa
// takes the extension there; its uint forms need 1.30); glslang knows no such extension, and
// has the functions as core from 4.00.
// GL_EXT_shader_integer_mix: mix() selecting ints, uints and bools, from GLSL 1.30 (Mesa refuses
// the extension's mix(bool, bool, bool) under 1.10 and 1.20).
const ExtensionFunctions kTable[] = {
    {"GL_ARB_shading_language_packing", 130, 150, false, false,
     "uint packSnorm2x16(vec2); vec2 unpackSnorm2x16(uint); uint packUnorm2x16(vec2); "
     "vec2 unpackUnorm2x16(uint); uint packHalf2x16(vec2); vec2 unpackHalf2x16(uint); "
     "uint packSnorm4x8(vec4); vec4 unpackSnorm4x8(uint); uint packUnorm4x8(vec4); vec4 unpackUnorm4x8(uint);",
     {""}},
    {"GL_ARB_derivative_control", 110, 400, true, false,
     "@ dFdxFine(@); @ dFdyFine(@); @ dFdxCoarse(@); @ dFdyCoarse(@); @ fwidthFine(@); @ fwidthCoarse(@);",
     {"float", "vec2", "vec3", "vec4"}},
    {"GL_ARB_shader_bit_encoding", 130, 150, false, false, "@;",
     {"int floatBitsToInt(float)", "ivec2 floatBitsToInt(vec2)", "ivec3 floatBitsToInt(vec3)",
      "ivec4 floatBitsToInt(vec4)", "uint floatBitsToUint(float)", "uvec2 floatBitsToUint(vec2)",
      "uvec3 floatBitsToUint(vec3)", "uvec4 floatBitsToUint(vec4)", "float intBitsToFloat(int)",
      "vec2 intBitsToFloat(ivec2)", "vec3 intBitsToFloat(ivec3)", "vec4 intBitsToFloat(ivec4)",
      "float uintBitsToFloat(uint)", "vec2 uintBitsToFloat(uvec2)", "vec3 uintBitsToFloat(uvec3)",
      "vec4 uintBitsToFloat(uvec4)"}},
    {"GL_ARB_texture_query_lod", 130, 150, false, false, "vec2 textureQueryLOD(@);",
     {"sampler1D, float", "sampler2D, vec2", "sampler3D, vec3", "samplerCube, vec3",
      "sampler1DArray, float", "sampler2DArray, vec2", "isampler1D, float", "isampler2D, vec2",
      "isampler3D, vec3", "isamplerCube, vec3", "isampler1DArray, float", "isampler2DArray, vec2",
      "usampler1D, float", "usampler2D, vec2", "usampler3D, vec3", "usamplerCube, vec3",
      "usampler1DArray, float", "usampler2DArray, vec2", "sampler1DShadow, float",
      "sampler2DShadow, vec2", "samplerCubeShadow, vec3", "sampler1DArrayShadow, float",
      "sampler2DArrayShadow, vec2"}},
    {"GL_MESA_shader_integer_functions", 110, 400, false, true,
     "@ bitfieldExtract(@, int, int); @ bitfieldInsert(@, @, int, int); @ bitfieldReverse(@); "
     "# bitCount(@); # findLSB(@); # findMSB(@);",
     {"int", "ivec2", "ivec3", "ivec4"}},
    {"GL_MESA_shader_integer_functions", 110, 400, false, true,
     "@ frexp(@, out #); @ ldexp(@, #);", {"float", "vec2", "vec3", "vec4"}},
    {"GL_MESA_shader_integer_functions", 110, 400, false, true, "void imulExtended(@, @, out @, out @);",
     {"int", "ivec2", "ivec3", "ivec4"}},
    {"GL_MESA_shader_integer_functions", 130, 400, false, true,
     "@ bitfieldExtract(@, int, int); @ bitfieldInsert(@, @, int, int); @ bitfieldReverse(@); "
     "# bitCount(@); # findLSB(@); # findMSB(@); "
     "@ uaddCarry(@, @, out @); @ usubBorrow(@, @, out @); void umulExtended(@, @, out @, out @);",
     {"uint", "uvec2", "uvec3", "uvec4"}},
    {"GL_EXT_shader_integer_mix", 130, 150, false, false, "@;",
     {"int mix(int, int, bool)", "ivec2 mix(ivec2, ivec2, bvec2)", "ivec3 mix(ivec3, ivec3, bvec3)",
      "ivec4 mix(ivec4, ivec4, bvec4)", "bool mix(bool, bool, bool)", "bvec2 mix(bvec2, bvec2, bvec2)",
      "bvec3 mix(bvec3, bvec3, bvec3)", "bvec4 mix(bvec4, bvec4, bvec4)", "uint mix(uint, uint, bool)",
      "uvec2 mix(uvec2, uvec2, bvec2)", "uvec3 mix(uvec3, uvec3, bvec3)", "uvec4 mix(uvec4, uvec4, bvec4)"}},
};

void skipBlanks(std::string_view line, size_t& at) {
  while (at < line.size() && (line[at] == ' ' || line[at] == '\t')) ++at;
}

std::string_view word(std::string_view line, size_t& at) {
  size_t start = at;
  while (at < line.size() && (std::isalnum(static_cast<unsigned char>(line[at])) || line[at] == '_')) ++at;
  return line.substr(start, at - start);
}

// `#extension NAME : behaviour` on this line, with behaviour enable, require or warn.
bool enables(std::string_view line, std::string_view name) {
  size_t at = 0;
  skipBlanks(line, at);
  if (at >= line.size() || line[at++] != '#') return false;
  skipBlanks(line, at);
  if (word(line, at) != "extension") return false;
  skipBlanks(line, at);
  if (word(line, at) != name) return false;
  skipBlanks(line, at);
  if (at >= line.size() || line[at++] != ':') return false;
  skipBlanks(line, at);
  std::string_view behaviour = word(line, at);
  return behaviour == "enable" || behaviour == "require" || behaviour == "warn";
}

// The offsets of the lines of the text that enable the extension.
std::vector<size_t> linesEnabling(std::string_view text, std::string_view name) {
  std::vector<size_t> starts;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    if (enables(text.substr(start, end - start), name)) starts.push_back(start);
    start = end + 1;
  }
  return starts;
}

bool textEnables(std::string_view text, std::string_view name) { return !linesEnabling(text, name).empty(); }

// int for a scalar type, ivecN for an N-component vector type.
std::string signedIntegerOfSize(std::string_view type) {
  char last = type.empty() ? ' ' : type.back();
  return last >= '2' && last <= '4' && type.find("vec") != std::string_view::npos ? std::string("ivec") + last : "int";
}

std::string expand(const ExtensionFunctions& e) {
  std::string out;
  for (const char* type : e.types) {
    std::string p = e.prototypes, integer = signedIntegerOfSize(type);
    for (size_t at = p.find_first_of("@#"); at != std::string::npos; at = p.find_first_of("@#", at + 1))
      p.replace(at, 1, p[at] == '@' ? type : integer.c_str());
    out += p + "\n";
  }
  return out;
}

bool offered(const ExtensionFunctions& e, const VersionDirective& version, ShaderStage stage, std::string_view text) {
  return !version.es && version.number >= e.fromVersion && (!e.fragmentOnly || stage == ShaderStage::Fragment) &&
         textEnables(text, e.name);
}

}  // namespace

std::string extensionPrototypes(const VersionDirective& version, ShaderStage stage, std::string_view text) {
  std::string out;
  for (const ExtensionFunctions& e : kTable)
    if (version.number < e.glslangVersion && offered(e, version, stage, text)) out += expand(e);
  return out;
}

int loweringVersionForExtensions(const VersionDirective& version, ShaderStage stage, std::string_view text) {
  int needed = 0;
  for (const ExtensionFunctions& e : kTable)
    if (offered(e, version, stage, text)) needed = std::max(needed, e.glslangVersion);
  return needed;
}

std::vector<SourceInsertion> hideUnknownExtensionLines(const VersionDirective& version, ShaderStage stage,
                                                       std::string_view text) {
  std::vector<SourceInsertion> out;
  std::vector<std::string_view> done;
  for (const ExtensionFunctions& e : kTable) {
    if (!e.unknownToGlslang || !offered(e, version, stage, text)) continue;
    if (std::find(done.begin(), done.end(), e.name) != done.end()) continue;
    done.push_back(e.name);
    for (size_t start : linesEnabling(text, e.name)) out.push_back({start, "//"});
  }
  return out;
}

}  // namespace pipette::frontend
