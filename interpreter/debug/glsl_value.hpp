// GLSL values for the debugger: raw 32-bit words plus their GLSL type, printed as GLSL writes
// them (vec3(0.5, 0.25, 1.0), mat2(vec2(1.0, 0.0), vec2(0.0, 1.0)) by column, true, 3, 3u,
// Light(position: vec3(...), color: vec3(...)), float[3](1.0, 2.0, 3.0)), turned into JSON
// (numbers, arrays, objects) for traces, and split into children for a variables view.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "interpreter/debug/glsl_type.hpp"

namespace pipette::interp::debug {

struct Value {
  GlslType type;
  std::vector<uint32_t> words;  // type.words of them, flattened as in the register file
};

// One scalar word as GLSL writes it: 0.5, 1.0, -0.0, 1e+30, nan, inf; 3; 3u; true.
std::string formatScalar(ScalarKind scalar, uint32_t word);
// A whole value; arrays longer than `maxElements` are cut with "..." (0: never).
std::string formatValue(const GlslType& type, std::span<const uint32_t> words, uint32_t maxElements = 0);
inline std::string formatValue(const Value& v, uint32_t maxElements = 0) {
  return formatValue(v.type, v.words, maxElements);
}

// JSON: numbers (a float as the shortest decimal that reads back as the same float; NaN and
// infinities, which JSON cannot hold, as the strings "NaN", "Infinity", "-Infinity"), true and
// false, arrays for vectors, matrices (of columns) and arrays, objects for structs, the slot
// number for a sampler.
nlohmann::json toJson(const GlslType& type, std::span<const uint32_t> words);
inline nlohmann::json toJson(const Value& v) { return toJson(v.type, v.words); }

// The parts a variables view expands a value into: vector components (x, y, z, w), matrix
// columns ([0], [1], ...), struct members by name, array elements ([i]). Empty for scalars.
struct ValuePart {
  std::string name;
  const GlslType* type;
  uint32_t offset;  // first word within the value
};
std::vector<ValuePart> partsOf(const GlslType& type);

// Whether any float component of the value is a NaN or an infinity.
bool hasNanOrInf(const GlslType& type, std::span<const uint32_t> words);

}  // namespace pipette::interp::debug
