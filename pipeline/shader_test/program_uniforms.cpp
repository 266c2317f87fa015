// Values are parsed as shader_runner parses them: floats with strtod (0x... is a float's bit
// pattern), ints and uints with strtol/strtoul in base 0; exactly as many as the type has
// components (shader_runner reads up to that many and does not check).
#include "pipeline/shader_test/program_uniforms.hpp"

#include <bit>
#include <cerrno>
#include <cstring>
#include <cstdlib>

namespace pipette::shader_test {

namespace {

enum class ValueKind { Float, Int, Uint };

struct UniformType {
  ValueKind kind = ValueKind::Float;
  int count = 1;
};

// "float" "vec3" "int" "ivec2" "uint" "uvec4" "bool" "bvec2" "double" "dvec3" "mat4" "mat2x3" "dmat3".
std::optional<UniformType> parseType(const std::string& t) {
  auto digit = [&](size_t i) { return i < t.size() && t[i] >= '2' && t[i] <= '4' ? t[i] - '0' : 0; };
  if (t == "float" || t == "double") return UniformType{ValueKind::Float, 1};
  if (t == "int" || t == "bool") return UniformType{ValueKind::Int, 1};
  if (t == "uint") return UniformType{ValueKind::Uint, 1};
  if (t.size() == 4 && t.starts_with("vec") && digit(3)) return UniformType{ValueKind::Float, digit(3)};
  if (t.size() == 5 && t.starts_with("dvec") && digit(4)) return UniformType{ValueKind::Float, digit(4)};
  if (t.size() == 5 && (t.starts_with("ivec") || t.starts_with("bvec")) && digit(4)) return UniformType{ValueKind::Int, digit(4)};
  if (t.size() == 5 && t.starts_with("uvec") && digit(4)) return UniformType{ValueKind::Uint, digit(4)};
  size_t m = t.starts_with("dmat") ? 4 : t.starts_with("mat") ? 3 : 0;
  if (m && digit(m)) {
    int columns = digit(m);
    if (t.size() == m + 1) return UniformType{ValueKind::Float, columns * columns};
    if (t.size() == m + 3 && t[m + 1] == 'x' && digit(m + 2)) return UniformType{ValueKind::Float, columns * digit(m + 2)};
  }
  return std::nullopt;
}

// Exactly as many values as the type has components: a missing one would silently be 0 (or,
// in shader_runner, whatever its array held), and an extra one was meant for something else.
std::optional<std::string> parseNumbers(const TestCommand& c, const UniformType& type, std::vector<float>& f,
                                        std::vector<int32_t>& i) {
  // (A wrong count reaches here only with piglit's leniency: the runner refuses it otherwise.)
  std::vector<std::string> words = c.valueWords;
  words.resize(size_t(type.count), "0");
  for (const std::string& word : words) {
    const char* s = word.c_str();
    char* end = nullptr;
    if (type.kind == ValueKind::Float && (std::strncmp(s, "0x", 2) == 0 || std::strncmp(s, "0X", 2) == 0))
      f.push_back(std::bit_cast<float>(static_cast<uint32_t>(std::strtoul(s, &end, 16))));  // bit pattern
    else if (type.kind == ValueKind::Float) f.push_back(std::strtof(s, &end));
    else if (type.kind == ValueKind::Int) i.push_back(static_cast<int32_t>(std::strtoll(s, &end, 0)));
    else i.push_back(static_cast<int32_t>(static_cast<uint32_t>(std::strtoull(s, &end, 0))));
    if (end == s) return "uniform " + c.typeName + " " + c.name + ": '" + word + "' is not a number";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> uniformCountError(const TestCommand& c) {
  std::optional<int> count = uniformValueCount(c.typeName);
  if (!count || c.valueWords.size() == size_t(*count)) return std::nullopt;
  return "uniform " + c.typeName + " " + c.name + " takes " + std::to_string(*count) +
         (*count == 1 ? " value" : " values") + ", and the line gives " + std::to_string(c.valueWords.size());
}

std::optional<int> uniformValueCount(const std::string& typeName) {
  std::optional<UniformType> type = parseType(typeName);
  return type ? std::optional<int>(type->count) : std::nullopt;
}

ProgramUniforms::ProgramUniforms(const pipeline::ShaderProgram& program) : program_(program) {
  const frontend::Reflection* stages[2] = {&program.vertexShader.reflection, &program.fragmentShader.reflection};
  for (size_t s = 0; s < 2; ++s) {
    data_[s].emplace_back(*stages[s]);
    for (const frontend::UniformBlock& b : stages[s]->blocks)
      if (!b.defaultBlock && !b.storageBuffer) data_[s].emplace_back(*stages[s], b.name);
  }
}

// The frontend renames a student's name that is a later keyword or a Vulkan type name
// (`uniform sampler2D sampler;` becomes pipette_sampler); the test still says "sampler".
std::string ProgramUniforms::spirvName(const std::string& name) const {
  std::string base = name.substr(0, name.find_first_of("[."));
  for (const frontend::Reflection* r : {&program_.vertexShader.reflection, &program_.fragmentShader.reflection}) {
    for (const frontend::SamplerBinding& s : r->samplers)
      if (s.name == "pipette_" + base) return "pipette_" + name;
    for (const frontend::UniformVariable& u : r->uniforms)
      if (u.name.starts_with("pipette_" + base) && !u.name.starts_with(base)) return "pipette_" + name;
  }
  return name;
}

bool ProgramUniforms::isSampler(const std::string& name) const {
  // "tex", "tex[2]", and samplers inside structs: "s.tex", "lights[1].shadowMap[0]".
  std::string base = name.ends_with(']') ? name.substr(0, name.rfind('[')) : name;
  for (const frontend::Reflection* r : {&program_.vertexShader.reflection, &program_.fragmentShader.reflection})
    for (const frontend::SamplerBinding& s : r->samplers)
      if (s.name == base || s.displayName == base) return true;
  return false;
}

std::optional<std::string> ProgramUniforms::set(const TestCommand& c) {
  std::optional<UniformType> type = parseType(c.typeName);
  if (!type) return "unknown uniform type '" + c.typeName + "'";
  std::vector<float> floats;
  std::vector<int32_t> ints;
  if (std::optional<std::string> error = parseNumbers(c, *type, floats, ints)) return error;
  const std::string name = isSampler(c.name) || hasUniform(c.name) ? c.name : spirvName(c.name);
  if (type->kind == ValueKind::Int && type->count == 1 && isSampler(name)) {
    samplerUnits_[name] = ints[0];
    return std::nullopt;
  }
  bool found = false;
  for (std::vector<frontend::UniformData>& stage : data_)
    for (frontend::UniformData& d : stage) {
    if (!d.has(name)) continue;
    found = true;
    // A type that does not match the declaration is GL_INVALID_OPERATION: glUniform does
    // nothing and shader_runner goes on, so the value stays as it was.
    if (type->kind == ValueKind::Float) d.set(name, std::span<const float>(floats));
    else if (type->kind == ValueKind::Int) d.set(name, std::span<const int32_t>(ints));
    else d.set(name, std::span<const uint32_t>(reinterpret_cast<const uint32_t*>(ints.data()), ints.size()));
    }
  if (!found) return "cannot get location of uniform \"" + c.name + "\"";
  return std::nullopt;
}

std::vector<pipeline::UniformBinding> ProgramUniforms::bindings(int stage) const {
  std::vector<pipeline::UniformBinding> out;
  for (const frontend::UniformData& d : data_[size_t(stage)])
    if (!d.bytes().empty()) out.push_back({uint32_t(d.set()), uint32_t(d.binding()), d.bytes()});
  return out;
}

bool ProgramUniforms::hasUniform(const std::string& name) const {
  for (const std::vector<frontend::UniformData>& stage : data_)
    for (const frontend::UniformData& d : stage)
      if (d.has(name)) return true;
  return false;
}

int ProgramUniforms::samplerUnit(const std::string& name) const {
  auto it = samplerUnits_.find(name);
  return it == samplerUnits_.end() ? 0 : it->second;
}

}  // namespace pipette::shader_test
