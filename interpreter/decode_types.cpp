// Types and constants. Every type is flattened to 32-bit words: a vector is its components,
// a matrix its columns one after another (column-major, as GLSL indexes it), an array its
// elements, a struct its members in order. Constants are placed in registers and broadcast
// into every lane once, so instructions read them like any other value.
#include <algorithm>

#include "interpreter/decode_internal.hpp"

namespace pipette::interp {

std::string capabilityName(uint32_t capability) {
  switch (static_cast<spv::Capability>(capability)) {
    case spv::CapabilityFloat16: return "Float16 (16-bit floats)";
    case spv::CapabilityFloat64: return "Float64 (double precision)";
    case spv::CapabilityInt64: return "Int64 (64-bit integers)";
    case spv::CapabilityInt16: return "Int16 (16-bit integers)";
    case spv::CapabilityInt8: return "Int8 (8-bit integers)";
    case spv::CapabilityGeometry: return "Geometry (geometry shaders)";
    case spv::CapabilityTessellation: return "Tessellation";
    case spv::CapabilityAtomicStorage: return "AtomicStorage (atomic counters)";
    case spv::CapabilityStorageImageExtendedFormats: return "StorageImageExtendedFormats";
    case spv::CapabilityImageBuffer: return "ImageBuffer";
    case spv::CapabilitySampledBuffer: return "SampledBuffer (samplerBuffer)";
    case spv::CapabilityImageMSArray: return "ImageMSArray";
    case spv::CapabilityStorageImageMultisample: return "StorageImageMultisample";
    case spv::CapabilityVariablePointers: return "VariablePointers";
    case spv::CapabilitySubgroupBallotKHR: return "SubgroupBallotKHR";
    case spv::CapabilityGroupNonUniform: return "GroupNonUniform (subgroup operations)";
    default: return "capability #" + std::to_string(capability);
  }
}

void ModuleDecoder::decodeTypeOrConstant(const RawInstruction& ri) {
  switch (ri.op) {
    case spv::OpTypeVoid: case spv::OpTypeBool: case spv::OpTypeInt: case spv::OpTypeFloat:
    case spv::OpTypeVector: case spv::OpTypeMatrix: case spv::OpTypeArray:
    case spv::OpTypeRuntimeArray: case spv::OpTypeStruct: case spv::OpTypePointer:
    case spv::OpTypeFunction: case spv::OpTypeImage: case spv::OpTypeSampler:
    case spv::OpTypeSampledImage: case spv::OpTypeForwardPointer:
      decodeType(ri);
      break;
    case spv::OpConstant: case spv::OpConstantTrue: case spv::OpConstantFalse:
    case spv::OpConstantComposite: case spv::OpConstantNull: case spv::OpSpecConstant:
    case spv::OpSpecConstantTrue: case spv::OpSpecConstantFalse:
    case spv::OpSpecConstantComposite: case spv::OpUndef: case spv::OpSpecConstantOp:
      decodeConstant(ri);
      break;
    default:
      break;
  }
}

void ModuleDecoder::decodeType(const RawInstruction& ri) {
  Module& m = d_.module();
  uint32_t id = ri.operand(1);
  Type& t = m.types[id];
  auto elementOf = [&](uint32_t i) -> const Type& { return m.types[ri.operand(i)]; };
  switch (ri.op) {
    case spv::OpTypeVoid: t.kind = TypeKind::Void; break;
    case spv::OpTypeBool: t.kind = TypeKind::Bool; t.scalar = ScalarKind::Bool; t.words = 1; break;
    case spv::OpTypeInt:
      if (ri.operand(2) != 32) {
        d_.refuse(ri, std::to_string(ri.operand(2)) + "-bit integers are not implemented");
        return;
      }
      t.kind = TypeKind::Int;
      t.scalar = ri.operand(3) ? ScalarKind::Int : ScalarKind::UInt;
      t.words = 1;
      break;
    case spv::OpTypeFloat:
      if (ri.operand(2) != 32) {
        d_.refuse(ri, std::to_string(ri.operand(2)) + "-bit floats are not implemented");
        return;
      }
      t.kind = TypeKind::Float; t.scalar = ScalarKind::Float; t.words = 1;
      break;
    case spv::OpTypeVector: case spv::OpTypeMatrix: case spv::OpTypeArray: {
      const Type& e = elementOf(2);
      t.kind = ri.op == spv::OpTypeVector ? TypeKind::Vector
             : ri.op == spv::OpTypeMatrix ? TypeKind::Matrix : TypeKind::Array;
      t.element = ri.operand(2);
      t.scalar = e.scalar;
      t.holdsOpaque = e.holdsOpaque;
      if (ri.op == spv::OpTypeArray) {
        bool isConstant = false;
        t.count = d_.constantValue(ri.operand(3), &isConstant);
        if (!isConstant) {
          d_.refuse(ri, "arrays sized by specialization-constant expressions are not implemented");
          return;
        }
      } else {
        t.count = ri.operand(3);
      }
      uint64_t words = uint64_t(e.words) * t.count;
      if (words > (1u << 20)) {
        d_.refuse(ri, "a type of " + std::to_string(words) + " components is too large to run");
        return;
      }
      t.words = static_cast<uint32_t>(words);
      break;
    }
    case spv::OpTypeRuntimeArray:
      t.kind = TypeKind::RuntimeArray; t.element = ri.operand(2); t.words = 0;
      t.holdsOpaque = elementOf(2).holdsOpaque;
      break;
    case spv::OpTypeStruct:
      t.kind = TypeKind::Struct;
      for (uint32_t i = 2; i < ri.wordCount; ++i) t.members.push_back(ri.w[i]);
      finishStruct(id);
      break;
    case spv::OpTypePointer:
      t.kind = TypeKind::Pointer; t.storageClass = ri.operand(2); t.element = ri.operand(3);
      t.words = 1;
      break;
    case spv::OpTypeFunction: t.kind = TypeKind::Function; break;
    case spv::OpTypeImage:
      decodeImageType(ri, t);
      break;
    case spv::OpTypeSampler: t.kind = TypeKind::Sampler; t.words = 1; t.holdsOpaque = true; break;
    case spv::OpTypeSampledImage: {
      const Type& image = elementOf(2);
      t = image;
      t.kind = TypeKind::SampledImage;
      t.element = ri.operand(2);
      break;
    }
    default:
      d_.refuse(ri, std::string(opcodeName(ri.op)) + " is not implemented");
  }
}

void ModuleDecoder::decodeImageType(const RawInstruction& ri, Type& t) {
  t.kind = TypeKind::Image;
  t.words = 1;  // a handle: the image table slot
  t.holdsOpaque = true;
  t.element = ri.operand(2);
  t.scalar = d_.module().types[ri.operand(2)].scalar;
  switch (ri.operand(3)) {
    case spv::Dim1D: t.dim = ImageDim::Dim1D; break;
    case spv::Dim2D: t.dim = ImageDim::Dim2D; break;
    case spv::Dim3D: t.dim = ImageDim::Dim3D; break;
    case spv::DimCube: t.dim = ImageDim::Cube; break;
    case spv::DimRect: t.dim = ImageDim::Rect; break;
    default: d_.refuse(ri, "this image dimensionality is not implemented"); return;
  }
  t.depthImage = ri.operand(4) == 1;
  t.arrayed = ri.operand(5) != 0;
  t.multisampled = ri.operand(6) != 0;
}

void ModuleDecoder::finishStruct(uint32_t id) {
  Type& t = d_.module().types[id];
  uint32_t offset = 0;
  ScalarKind scalar = ScalarKind::None;
  bool first = true, uniformScalar = true;
  for (uint32_t member : t.members) {
    const Type& mt = d_.module().types[member];
    t.memberOffsets.push_back(offset);
    offset += mt.words;
    if (first) scalar = mt.scalar;
    else if (mt.scalar != scalar) uniformScalar = false;
    first = false;
    t.holdsOpaque = t.holdsOpaque || mt.holdsOpaque;
  }
  t.words = offset;
  t.scalar = uniformScalar ? scalar : ScalarKind::None;
}

void ModuleDecoder::decodeConstant(const RawInstruction& ri) {
  Module& m = d_.module();
  uint32_t typeId = ri.operand(1), id = ri.operand(2);
  const Type& t = m.types[typeId];
  std::vector<uint32_t> words;
  switch (ri.op) {
    case spv::OpConstant: case spv::OpSpecConstant:
      words.push_back(ri.operand(3));
      break;
    case spv::OpConstantTrue: case spv::OpSpecConstantTrue: words.push_back(1); break;
    case spv::OpConstantFalse: case spv::OpSpecConstantFalse: words.push_back(0); break;
    case spv::OpConstantComposite: case spv::OpSpecConstantComposite:
      for (uint32_t i = 3; i < ri.wordCount; ++i) {
        auto it = d_.constWords.find(ri.w[i]);
        if (it == d_.constWords.end()) {
          d_.refuse(ri, "composite constant refers to a non-constant");
          return;
        }
        words.insert(words.end(), it->second.begin(), it->second.end());
      }
      break;
    case spv::OpConstantNull: case spv::OpUndef:
      words.assign(t.words, 0);
      break;
    default:
      d_.refuse(ri, std::string(opcodeName(ri.op)) +
                        " (a specialization-constant expression) is not implemented");
      return;
  }
  if (words.size() != t.words) {
    d_.refuse(ri, "constant does not match the size of its type");
    return;
  }
  uint32_t reg = d_.defineResult(typeId, id);
  d_.constWords[id] = words;
  m.initialValues.push_back({reg, words});
}

}  // namespace pipette::interp
