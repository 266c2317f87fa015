// Filling a block's bytes. Addresses follow the decorations: element e of an array at
// offset + e * ArrayStride; column c, row r of a column-major matrix at c * MatrixStride + 4r
// (row-major: r * MatrixStride + 4c); a bool is a 32-bit 0 or 1.
#include "frontend/uniform_data.hpp"

#include <charconv>
#include <cstring>

#include "frontend/closest_name.hpp"

namespace pipette::frontend {

UniformData::UniformData(const Reflection& reflection, std::string_view blockName) {
  const UniformBlock* block = reflection.findBlock(blockName);
  if (!block) return;
  blockName_ = block->name;
  set_ = block->set;
  binding_ = block->binding;
  for (const UniformVariable& u : reflection.uniforms)
    if (u.blockName == block->name && u.set == block->set && u.binding == block->binding) uniforms_.push_back(u);
  bytes_.assign(block->size, 0);
  applyInitializers(reflection);
}

// Uniform initializers are the values uniforms start with (GLSL 1.20 section 4.3.5).
void UniformData::applyInitializers(const Reflection& reflection) {
  for (const UniformInitializer& init : reflection.uniformInitializers) {
    if (!has(init.name)) continue;
    if (init.kind == UniformInitializer::Kind::Float) {
      std::vector<float> v(init.values.begin(), init.values.end());
      set(init.name, std::span<const float>(v));
    } else if (init.kind == UniformInitializer::Kind::Uint) {
      std::vector<uint32_t> v(init.values.begin(), init.values.end());
      set(init.name, std::span<const uint32_t>(v));
    } else {
      std::vector<int32_t> v(init.values.begin(), init.values.end());
      set(init.name, std::span<const int32_t>(v));
    }
  }
}

bool UniformData::set(std::string_view name, std::span<const float> v, std::string* error) {
  return setValues(name, ValueKind::Float, v.data(), v.size(), error);
}
bool UniformData::set(std::string_view name, std::span<const int32_t> v, std::string* error) {
  return setValues(name, ValueKind::Int, v.data(), v.size(), error);
}
bool UniformData::set(std::string_view name, std::span<const uint32_t> v, std::string* error) {
  return setValues(name, ValueKind::Uint, v.data(), v.size(), error);
}

std::vector<std::string> UniformData::names() const {
  std::vector<std::string> out;
  for (const UniformVariable& u : uniforms_) out.push_back(u.displayName);
  return out;
}

bool UniformData::has(std::string_view name) const {
  Target t;
  return resolve(name, t, nullptr);
}

namespace {

void fail(std::string* error, std::string message) {
  if (error) *error = std::move(message);
}

std::string describe(const UniformVariable& u) {
  std::string type = u.typeName + (u.arraySize ? "[" + std::to_string(u.arraySize) + "]" : "");
  return "'" + u.displayName + "' is " + type;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size() && i < 40; ++i) s += (i ? ", " : "") + names[i];
  if (names.size() > 40) s += ", ...";
  return s.empty() ? "(none)" : s;
}

}  // namespace

bool UniformData::resolve(std::string_view name, Target& target, std::string* error) const {
  for (const UniformVariable& u : uniforms_)
    if (u.name == name || u.displayName == name) return target = {&u, 0, false}, true;
  size_t open = name.rfind('[');
  if (open != std::string_view::npos && name.back() == ']') {
    int index = -1;
    std::string_view digits = name.substr(open + 1, name.size() - open - 2);
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
    std::string_view base = name.substr(0, open);
    for (const UniformVariable& u : uniforms_) {
      if ((u.name != base && u.displayName != base) || u.arraySize == 0) continue;
      if (ec != std::errc() || end != digits.data() + digits.size() || index < 0 || index >= u.arraySize)
        return fail(error, describe(u) + "; index " + std::string(digits) + " is out of range"), false;
      return target = {&u, index, true}, true;
    }
  }
  std::vector<std::string> members, all = names();
  for (const UniformVariable& u : uniforms_)
    if (u.displayName.starts_with(std::string(name) + ".") || u.displayName.starts_with(std::string(name) + "["))
      members.push_back(u.displayName);
  if (!members.empty())
    return fail(error, "'" + std::string(name) + "' is a struct or an array of structs; set its members: " +
                           joinNames(members)), false;
  std::string message = "no uniform named '" + std::string(name) + "' in " +
                        (blockName_.empty() ? std::string("this shader") : blockName_);
  std::string closest = closestName(name, all);
  if (!closest.empty()) message += "; did you mean '" + closest + "'?";
  message += " (uniforms: " + joinNames(all) + ")";
  return fail(error, message), false;
}

bool UniformData::checkKind(const UniformVariable& u, ValueKind kind, std::string_view name,
                            std::string* error) const {
  bool floatTarget = u.scalarKind == ScalarKind::Float || u.scalarKind == ScalarKind::Double;
  bool intTarget = u.scalarKind == ScalarKind::Int || u.scalarKind == ScalarKind::Uint;
  bool ok = u.scalarKind == ScalarKind::Bool || (floatTarget && kind == ValueKind::Float) ||
            (intTarget && kind != ValueKind::Float);
  if (!ok) {
    const char* given = kind == ValueKind::Float ? "float" : kind == ValueKind::Int ? "int" : "uint";
    fail(error, describe(u) + "; it cannot be set from " + given + " values");
  }
  return ok;
}

bool UniformData::setValues(std::string_view name, ValueKind kind, const void* values, size_t count,
                            std::string* error) {
  Target t;
  if (!resolve(name, t, error)) return false;
  const UniformVariable& u = *t.uniform;
  if (!checkKind(u, kind, name, error)) return false;
  size_t perElement = static_cast<size_t>(u.componentCount * u.columns);
  size_t maxElements = u.arraySize == 0 ? 1 : static_cast<size_t>(u.arraySize - t.firstElement);
  size_t elements = perElement ? count / perElement : 0;
  bool exact = u.arraySize == 0 ? count == perElement : (count % perElement == 0 && elements >= 1 && elements <= maxElements);
  if (!exact) {
    std::string want = u.arraySize == 0 || t.indexed
                           ? std::to_string(perElement) + " value" + (perElement > 1 ? "s" : "")
                           : "a multiple of " + std::to_string(perElement) + " up to " + std::to_string(perElement * maxElements);
    return fail(error, describe(u) + ", which takes " + want + "; got " + std::to_string(count)), false;
  }
  for (size_t e = 0; e < elements; ++e) writeElement(u, t.firstElement + static_cast<int>(e), kind, values, e * perElement);
  return true;
}

void UniformData::writeElement(const UniformVariable& u, int element, ValueKind kind, const void* values,
                               size_t first) {
  uint32_t base = u.offset + static_cast<uint32_t>(element) * u.arrayStride;
  for (int c = 0; c < u.columns; ++c) {
    for (int r = 0; r < u.componentCount; ++r) {
      size_t index = first + static_cast<size_t>(c * u.componentCount + r);
      uint32_t scalarBytes = u.scalarKind == ScalarKind::Double ? 8 : 4;
      uint32_t at = base + (u.columns > 1 ? (u.rowMajor ? r * u.matrixStride + c * scalarBytes
                                                         : c * u.matrixStride + r * scalarBytes)
                                          : r * scalarBytes);
      if (at + scalarBytes > bytes_.size()) continue;
      uint8_t* dst = bytes_.data() + at;
      if (u.scalarKind == ScalarKind::Bool) {
        bool truth = kind == ValueKind::Float ? static_cast<const float*>(values)[index] != 0.0f
                                              : static_cast<const uint32_t*>(values)[index] != 0;
        uint32_t word = truth ? 1 : 0;
        std::memcpy(dst, &word, 4);
      } else if (u.scalarKind == ScalarKind::Double) {
        double d = static_cast<const float*>(values)[index];
        std::memcpy(dst, &d, 8);
      } else {
        std::memcpy(dst, static_cast<const uint32_t*>(values) + index, 4);  // float, int, uint: bit copies
      }
    }
  }
}

}  // namespace pipette::frontend
