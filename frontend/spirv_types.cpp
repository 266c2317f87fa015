// Naming SPIR-V types the way GLSL spells them, and peeling array levels.
#include "frontend/spirv_types.hpp"

namespace pipette::frontend {

ScalarKind scalarKindOf(const SpirvInfo& info, uint32_t id) {
  const SpirvType* t = info.type(id);
  if (!t) return ScalarKind::Unknown;
  switch (t->op) {
    case spv::OpTypeFloat: return t->width == 64 ? ScalarKind::Double : ScalarKind::Float;
    case spv::OpTypeInt: return t->isSigned ? ScalarKind::Int : ScalarKind::Uint;
    case spv::OpTypeBool: return ScalarKind::Bool;
    case spv::OpTypeVector: case spv::OpTypeMatrix: return scalarKindOf(info, t->element);
    case spv::OpTypeStruct: return ScalarKind::Struct;
    default: return ScalarKind::Opaque;
  }
}

std::string samplerTypeName(const SpirvInfo& info, const SpirvType& image) {
  static const char* kDims[] = {"1D", "2D", "3D", "Cube", "2DRect", "Buffer", "SubpassInput"};
  ScalarKind kind = scalarKindOf(info, image.element);
  std::string prefix = kind == ScalarKind::Int ? "i" : kind == ScalarKind::Uint ? "u" : "";
  std::string name = prefix + "sampler" + (image.dim < 7 ? kDims[image.dim] : "?");
  if (image.multisampled) name += "MS";
  if (image.arrayed) name += "Array";
  if (image.depth == 1) name += "Shadow";
  return name;
}

TypeLeaf leafOf(const SpirvInfo& info, uint32_t id) {
  TypeLeaf leaf;
  const SpirvType* t = info.type(id);
  leaf.kind = scalarKindOf(info, id);
  if (!t) return leaf;
  static const char* kScalar[] = {"float", "int", "uint", "bool", "double"};
  static const char* kPrefix[] = {"", "i", "u", "b", "d"};
  int k = static_cast<int>(leaf.kind);
  if (t->op == spv::OpTypeVector) {
    leaf.components = static_cast<int>(t->count);
    leaf.typeName = k < 5 ? std::string(kPrefix[k]) + "vec" + std::to_string(t->count) : "vec?";
  } else if (t->op == spv::OpTypeMatrix) {
    const SpirvType* column = info.type(t->element);
    leaf.columns = static_cast<int>(t->count);
    leaf.components = column ? static_cast<int>(column->count) : 0;
    std::string dims = leaf.columns == leaf.components ? std::to_string(leaf.columns)
                                                       : std::to_string(leaf.columns) + "x" + std::to_string(leaf.components);
    leaf.typeName = std::string(leaf.kind == ScalarKind::Double ? "d" : "") + "mat" + dims;
  } else if (t->op == spv::OpTypeStruct) {
    leaf.typeName = info.name(id).empty() ? "struct" : info.name(id);
  } else if (t->op == spv::OpTypeSampledImage) {
    const SpirvType* image = info.type(t->element);
    leaf.typeName = image ? samplerTypeName(info, *image) : "sampler";
  } else {
    leaf.typeName = k < 5 ? kScalar[k] : "opaque";
  }
  return leaf;
}

// Strips array levels; returns the element type id and fills the array sizes (outermost first).
uint32_t stripArrays(const SpirvInfo& info, uint32_t id, std::vector<uint32_t>& sizes) {
  for (const SpirvType* t = info.type(id); t && (t->op == spv::OpTypeArray || t->op == spv::OpTypeRuntimeArray);
       t = info.type(id)) {
    sizes.push_back(t->count);
    id = t->element;
  }
  return id;
}

std::string arraySuffix(const std::vector<uint32_t>& sizes) {
  std::string s;
  for (uint32_t n : sizes) s += "[" + (n ? std::to_string(n) : std::string()) + "]";
  return s;
}

}  // namespace pipette::frontend
