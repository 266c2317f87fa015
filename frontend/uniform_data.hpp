// The bytes of one uniform block laid out as its SPIR-V says (Offset, ArrayStride, MatrixStride,
// RowMajor), filled by name. The interpreter reads these bytes as they are; the pipeline fills
// them from scene files and test scripts.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/reflection.hpp"

namespace pipette::frontend {

class UniformData {
 public:
  UniformData() = default;
  // The block of `reflection` named `blockName` (type or instance name); an empty block (no
  // members, no bytes) when there is none.
  explicit UniformData(const Reflection& reflection, std::string_view blockName = "gl_DefaultUniformBlock");

  // Sets a uniform by its full name ("uLight.dir", "lights[1].color", "arr" or "arr[2]").
  // Values are components in GLSL order, matrices column by column. A whole array takes
  // arraySize elements; "arr[i]" takes one element or several consecutive ones from i.
  // int and uint values may set bool (stored as 4-byte 0/1); floats set float/double only.
  // On failure returns false and says why in *error (with the names that exist and the closest).
  bool set(std::string_view name, std::span<const float> values, std::string* error = nullptr);
  bool set(std::string_view name, std::span<const int32_t> values, std::string* error = nullptr);
  bool set(std::string_view name, std::span<const uint32_t> values, std::string* error = nullptr);

  bool has(std::string_view name) const;
  std::vector<std::string> names() const;  // display names, in block order

  const std::vector<uint8_t>& bytes() const { return bytes_; }
  const std::string& blockName() const { return blockName_; }
  int set() const { return set_; }
  int binding() const { return binding_; }
  bool empty() const { return uniforms_.empty(); }

 private:
  enum class ValueKind { Float, Int, Uint };
  struct Target {
    const UniformVariable* uniform = nullptr;
    int firstElement = 0;
    bool indexed = false;
  };
  void applyInitializers(const Reflection& reflection);
  bool setValues(std::string_view name, ValueKind kind, const void* values, size_t count, std::string* error);
  bool resolve(std::string_view name, Target& target, std::string* error) const;
  bool checkKind(const UniformVariable& u, ValueKind kind, std::string_view name, std::string* error) const;
  void writeElement(const UniformVariable& u, int element, ValueKind kind, const void* values, size_t first);

  std::string blockName_;
  int set_ = 0;
  int binding_ = 0;
  std::vector<UniformVariable> uniforms_;
  std::vector<uint8_t> bytes_;
};

}  // namespace pipette::frontend
