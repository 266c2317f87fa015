// A type as the student wrote it in GLSL (float, vec3, mat2x3, Light, float[4], sampler2D):
// its printable name and the structure to walk a value of it (vector size, matrix columns
// and rows, struct members with their names, array length), over the module's flattened words.
#pragma once
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "interpreter/module.hpp"

namespace pipette::interp::debug {

struct GlslType {
  enum class Kind : uint8_t { Void, Scalar, Vector, Matrix, Array, Struct, Opaque };
  Kind kind = Kind::Void;
  ScalarKind scalar = ScalarKind::None;  // scalars, vectors, matrices (leaf of arrays of them)
  uint32_t count = 0;  // vector components, matrix columns, array elements
  uint32_t rows = 0;   // matrix rows
  uint32_t words = 0;  // flattened 32-bit words of a value
  std::string name;    // the GLSL spelling: "vec3", "mat2x3", "Light", "float[4]", "sampler2D"
  // Array: {element}. Matrix: {column vector}. Struct: the members in order.
  std::vector<GlslType> members;
  std::vector<std::string> memberNames;  // struct members (OpMemberName)
  std::vector<uint32_t> memberOffsets;   // struct members: first word within the struct

  const GlslType& element() const { return members.front(); }
  bool isScalar() const { return kind == Kind::Scalar; }
  bool isNumeric() const { return kind == Kind::Scalar || kind == Kind::Vector || kind == Kind::Matrix; }
  // Components of a scalar, vector or matrix (a mat3 has 9); 0 for the other kinds.
  uint32_t components() const { return isNumeric() ? words : 0; }
  bool operator==(const GlslType& o) const;
  bool operator!=(const GlslType& o) const { return !(*this == o); }

  static GlslType scalarOf(ScalarKind scalar);
  static GlslType vectorOf(ScalarKind scalar, uint32_t size);  // size 1 gives the scalar
  static GlslType matrixOf(uint32_t columns, uint32_t rows);   // float matrices
  static GlslType arrayOf(const GlslType& element, uint32_t length);
};

// "float", "int", "uint", "bool"; the vector prefix ("", "i", "u", "b").
const char* scalarName(ScalarKind scalar);
const char* vectorPrefix(ScalarKind scalar);

// The part of a value at word `offset` (`words` long) within `type`, as a GLSL access path
// (".position", "[2]", "[1].color", ".y", "[0][2]" for a matrix element) and that part's type.
// A range that does not fit one member, element or component widens to its container.
struct TypePath {
  std::string path;
  const GlslType* type = nullptr;
  uint32_t offset = 0, words = 0;  // the (possibly widened) range within `type`
};
TypePath pathOf(const GlslType& type, uint32_t offset, uint32_t words);

// The GLSL type of SPIR-V type `typeId`. Struct member names are looked up by
// (struct type id << 32 | member index), as the decoder collects them from OpMemberName.
GlslType glslTypeOf(const Module& m, uint32_t typeId,
                    const std::unordered_map<uint64_t, std::string>& memberNames);

}  // namespace pipette::interp::debug
