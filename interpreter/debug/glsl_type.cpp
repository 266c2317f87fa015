// GLSL types from the module's SPIR-V types, their GLSL names, and access paths into them.
#include "interpreter/debug/glsl_type.hpp"

namespace pipette::interp::debug {

const char* scalarName(ScalarKind scalar) {
  switch (scalar) {
    case ScalarKind::Bool: return "bool";
    case ScalarKind::Int: return "int";
    case ScalarKind::UInt: return "uint";
    case ScalarKind::Float: return "float";
    default: return "void";
  }
}

const char* vectorPrefix(ScalarKind scalar) {
  switch (scalar) {
    case ScalarKind::Bool: return "b";
    case ScalarKind::Int: return "i";
    case ScalarKind::UInt: return "u";
    default: return "";
  }
}

bool GlslType::operator==(const GlslType& o) const {
  return kind == o.kind && scalar == o.scalar && count == o.count && rows == o.rows &&
         words == o.words && name == o.name && members == o.members && memberNames == o.memberNames;
}

GlslType GlslType::scalarOf(ScalarKind scalar) {
  GlslType t;
  t.kind = Kind::Scalar;
  t.scalar = scalar;
  t.count = 1;
  t.words = 1;
  t.name = scalarName(scalar);
  return t;
}

GlslType GlslType::vectorOf(ScalarKind scalar, uint32_t size) {
  if (size <= 1) return scalarOf(scalar);
  GlslType t;
  t.kind = Kind::Vector;
  t.scalar = scalar;
  t.count = size;
  t.words = size;
  t.name = std::string(vectorPrefix(scalar)) + "vec" + std::to_string(size);
  t.members = {scalarOf(scalar)};
  return t;
}

GlslType GlslType::matrixOf(uint32_t columns, uint32_t rows) {
  GlslType t;
  t.kind = Kind::Matrix;
  t.scalar = ScalarKind::Float;
  t.count = columns;
  t.rows = rows;
  t.words = columns * rows;
  t.name = "mat" + std::to_string(columns) + (columns == rows ? "" : "x" + std::to_string(rows));
  t.members = {vectorOf(ScalarKind::Float, rows)};
  return t;
}

GlslType GlslType::arrayOf(const GlslType& element, uint32_t length) {
  GlslType t;
  t.kind = Kind::Array;
  t.scalar = element.scalar;
  t.count = length;
  t.words = element.words * length;
  // float a[2][3] is an array of 2 float[3]: its name keeps the outer length first.
  const size_t dims = element.kind == Kind::Array ? element.name.find('[') : std::string::npos;
  t.name = dims == std::string::npos
               ? element.name + "[" + std::to_string(length) + "]"
               : element.name.substr(0, dims) + "[" + std::to_string(length) + "]" + element.name.substr(dims);
  t.members = {element};
  return t;
}

namespace {

std::string samplerName(const Type& t) {
  std::string name = vectorPrefix(t.scalar);
  name += t.kind == TypeKind::SampledImage ? "sampler" : "texture";
  switch (t.dim) {
    case ImageDim::Dim1D: name += "1D"; break;
    case ImageDim::Dim2D: name += "2D"; break;
    case ImageDim::Dim3D: name += "3D"; break;
    case ImageDim::Cube: name += "Cube"; break;
    case ImageDim::Rect: name += "2DRect"; break;
    case ImageDim::Buffer: name += "Buffer"; break;
  }
  if (t.multisampled) name += "MS";
  if (t.arrayed) name += "Array";
  if (t.depthImage && t.kind == TypeKind::SampledImage) name += "Shadow";
  return name;
}

GlslType opaqueType(std::string name) {
  GlslType t;
  t.kind = GlslType::Kind::Opaque;
  t.scalar = ScalarKind::UInt;
  t.count = 1;
  t.words = 1;
  t.name = std::move(name);
  return t;
}

}  // namespace

GlslType glslTypeOf(const Module& m, uint32_t typeId,
                    const std::unordered_map<uint64_t, std::string>& memberNames) {
  const Type& t = m.types[typeId];
  switch (t.kind) {
    case TypeKind::Bool: case TypeKind::Int: case TypeKind::Float:
      return GlslType::scalarOf(t.scalar);
    case TypeKind::Vector:
      return GlslType::vectorOf(t.scalar, t.count);
    case TypeKind::Matrix:
      return GlslType::matrixOf(t.count, m.types[t.element].count);
    case TypeKind::Array:
      return GlslType::arrayOf(glslTypeOf(m, t.element, memberNames), t.count);
    case TypeKind::Struct: {
      GlslType s;
      s.kind = GlslType::Kind::Struct;
      s.scalar = t.scalar;
      s.words = t.words;
      s.count = static_cast<uint32_t>(t.members.size());
      s.name = m.names[typeId].empty() ? "struct" : m.names[typeId];
      for (uint32_t i = 0; i < t.members.size(); ++i) {
        s.members.push_back(glslTypeOf(m, t.members[i], memberNames));
        auto name = memberNames.find((uint64_t(typeId) << 32) | i);
        s.memberNames.push_back(name != memberNames.end() ? name->second : "_" + std::to_string(i));
        s.memberOffsets.push_back(t.memberOffsets[i]);
      }
      return s;
    }
    case TypeKind::SampledImage: case TypeKind::Image:
      return opaqueType(samplerName(t));
    case TypeKind::Sampler:
      return opaqueType("sampler");
    case TypeKind::Pointer:
      return glslTypeOf(m, t.element, memberNames);
    default:
      return GlslType{};
  }
}

TypePath pathOf(const GlslType& type, uint32_t offset, uint32_t words) {
  static const char kComponents[] = "xyzw";
  TypePath p{"", &type, 0, type.words};
  for (;;) {
    const GlslType& t = *p.type;
    const uint32_t rel = offset - p.offset;
    if (rel == 0 && words == t.words) break;
    uint32_t index = 0, start = 0;
    const GlslType* part = nullptr;
    switch (t.kind) {
      case GlslType::Kind::Struct:
        for (uint32_t i = 0; i < t.members.size(); ++i)
          if (rel >= t.memberOffsets[i] && rel < t.memberOffsets[i] + t.members[i].words) index = i;
        part = &t.members[index];
        start = t.memberOffsets[index];
        break;
      case GlslType::Kind::Array: case GlslType::Kind::Matrix: case GlslType::Kind::Vector:
        part = &t.element();
        index = rel / part->words;
        start = index * part->words;
        break;
      default:
        break;
    }
    if (!part || rel + words > start + part->words) break;  // spans parts: the container it is
    if (t.kind == GlslType::Kind::Struct) p.path += "." + t.memberNames[index];
    else if (t.kind == GlslType::Kind::Vector && index < 4) p.path += std::string(".") + kComponents[index];
    else p.path += "[" + std::to_string(index) + "]";
    p.type = part;
    p.offset += start;
    p.words = part->words;
  }
  return p;
}

}  // namespace pipette::interp::debug
