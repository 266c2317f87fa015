// Global variables: where each lives in the register file, and how the host reaches it.
// Inputs and outputs become InterfaceVariables (gl_PerVertex-style blocks member by member),
// uniform blocks become BufferVariables with a byte-offset -> word copy list computed from
// the Offset/ArrayStride/MatrixStride decorations, samplers become image-table slots (those
// inside structs of glslang's UniformConstant default block too, see addMemberSamplers).
#include <algorithm>

#include "interpreter/decode_internal.hpp"

namespace pipette::interp {

namespace {

bool isHandle(const Type& t) {
  return t.kind == TypeKind::SampledImage || t.kind == TypeKind::Image || t.kind == TypeKind::Sampler;
}

Interpolation interpolationOf(const Decoder& d, uint32_t id) {
  if (d.hasDecoration(id, spv::DecorationFlat)) return Interpolation::Flat;
  if (d.hasDecoration(id, spv::DecorationNoPerspective)) return Interpolation::NoPerspective;
  return Interpolation::Smooth;
}

// Locations consumed by a type: one per vector/scalar, one per matrix column, arrays and
// structs add up their elements.
void collectSlots(const Module& m, uint32_t typeId, int32_t& location, uint32_t firstWord,
                  std::vector<InterfaceVariable::Slot>& out) {
  const Type& t = m.types[typeId];
  switch (t.kind) {
    case TypeKind::Array:
    case TypeKind::Matrix: {
      const Type& e = m.types[t.element];
      for (uint32_t i = 0; i < t.count; ++i)
        collectSlots(m, t.element, location, firstWord + i * e.words, out);
      break;
    }
    case TypeKind::Struct:
      for (size_t i = 0; i < t.members.size(); ++i)
        collectSlots(m, t.members[i], location, firstWord + t.memberOffsets[i], out);
      break;
    default:
      out.push_back({location, firstWord, t.words});
      location += 1;
      break;
  }
}

}  // namespace

void ModuleDecoder::decodeGlobalVariable(const RawInstruction& ri) {
  Module& m = d_.module();
  uint32_t pointerType = ri.operand(1), id = ri.operand(2), storage = ri.operand(3);
  uint32_t pointee = m.types[pointerType].element;
  const Type& t = m.types[pointee];
  if (t.kind == TypeKind::RuntimeArray ||
      (t.kind == TypeKind::Struct && !t.members.empty() &&
       m.types[t.members.back()].kind == TypeKind::RuntimeArray)) {
    d_.refuse(ri, "runtime-sized arrays (buffer blocks) are not implemented");
    return;
  }
  m.typeOfId[id] = pointerType;
  uint32_t offset = d_.allocate(t.words);
  d_.setStaticPointer(id, offset);
  switch (static_cast<spv::StorageClass>(storage)) {
    case spv::StorageClassInput:
      addInterfaceVariable(id, offset, false);
      break;
    case spv::StorageClassOutput:
      addInterfaceVariable(id, offset, true);
      m.perRunInit.push_back({offset, std::vector<uint32_t>(t.words, 0)});
      break;
    case spv::StorageClassUniform:
    case spv::StorageClassStorageBuffer:
    case spv::StorageClassPushConstant:
      addBufferVariable(id, offset, storage);
      break;
    case spv::StorageClassUniformConstant:
      if (t.kind == TypeKind::SampledImage || t.kind == TypeKind::Image ||
          t.kind == TypeKind::Sampler ||
          (t.kind == TypeKind::Array && (m.types[t.element].kind == TypeKind::SampledImage ||
                                         m.types[t.element].kind == TypeKind::Image))) {
        addImageVariable(id, offset);
      } else if (t.kind == TypeKind::Struct && t.holdsOpaque && d_.hasDecoration(pointee, spv::DecorationBlock)) {
        // glslang's default uniform block when a struct in it has a sampler member: the data
        // words come from the block's bytes, the sampler words hold image-table slots.
        addBufferVariable(id, offset, storage);
        std::string path;
        addMemberSamplers(ri, pointee, 0, path);
      } else {
        d_.refuse(ri, "loose uniforms outside a uniform block (OpenGL SPIR-V) are not "
                      "implemented; compile with relaxed Vulkan rules");
      }
      break;
    case spv::StorageClassPrivate: {
      std::vector<uint32_t> init(t.words, 0);
      if (ri.wordCount > 4) {
        auto it = d_.constWords.find(ri.operand(4));
        if (it != d_.constWords.end()) init = it->second;
      }
      m.perRunInit.push_back({offset, init});
      break;
    }
    default:
      d_.refuse(ri, "variables in storage class " + std::to_string(storage) +
                        " are not implemented");
  }
}

void ModuleDecoder::addInterfaceVariable(uint32_t varId, uint32_t offset, bool output) {
  Module& m = d_.module();
  uint32_t typeId = m.types[m.typeOfId[varId]].element;
  const Type& t = m.types[typeId];
  std::vector<InterfaceVariable>& list = output ? m.outputs : m.inputs;
  auto base = [&](uint32_t id) {
    InterfaceVariable v;
    v.interpolation = interpolationOf(d_, id);
    v.centroid = d_.hasDecoration(id, spv::DecorationCentroid);
    v.sample = d_.hasDecoration(id, spv::DecorationSample);
    return v;
  };
  bool memberBuiltIns = t.kind == TypeKind::Struct && !t.members.empty() &&
                        d_.memberDecoration(typeId, 0, spv::DecorationBuiltIn).has_value();
  if (memberBuiltIns) {
    for (uint32_t i = 0; i < t.members.size(); ++i) {
      InterfaceVariable v = base(varId);
      v.builtIn = static_cast<int32_t>(
          d_.memberDecoration(typeId, i, spv::DecorationBuiltIn).value_or(~0u));
      auto name = d_.memberNames.find((uint64_t(typeId) << 32) | i);
      v.name = name != d_.memberNames.end() ? name->second : "";
      v.typeId = t.members[i];
      v.words = m.types[v.typeId].words;
      v.scalar = m.types[v.typeId].scalar;
      v.memoryOffset = offset + t.memberOffsets[i] * kLanes;
      v.slots.push_back({-1, 0, v.words});
      list.push_back(v);
    }
    return;
  }
  InterfaceVariable v = base(varId);
  v.name = m.names[varId];
  v.typeId = typeId;
  v.words = t.words;
  v.scalar = t.scalar;
  v.memoryOffset = offset;
  if (auto b = d_.decoration(varId, spv::DecorationBuiltIn)) {
    v.builtIn = static_cast<int32_t>(*b);
    v.slots.push_back({-1, 0, v.words});
  } else {
    v.location = static_cast<int32_t>(d_.decoration(varId, spv::DecorationLocation).value_or(0));
    v.component = d_.decoration(varId, spv::DecorationComponent).value_or(0);
    int32_t location = v.location;
    collectSlots(m, typeId, location, 0, v.slots);
  }
  if (output && v.builtIn == spv::BuiltInFragDepth) m.writesFragDepth = true;
  list.push_back(v);
}

void ModuleDecoder::layoutCopies(uint32_t typeId, uint32_t byteOffset, uint32_t word,
                                 uint32_t matrixStride, bool rowMajor, BufferVariable& out) {
  const Module& m = d_.module();
  const Type& t = m.types[typeId];
  auto scalarAt = [&](uint32_t bytes, uint32_t w, ScalarKind k) {
    out.copies.push_back({bytes, w, k});
    out.byteSize = std::max(out.byteSize, bytes + 4);
  };
  switch (t.kind) {
    case TypeKind::Bool: case TypeKind::Int: case TypeKind::Float:
      scalarAt(byteOffset, word, t.scalar);
      break;
    case TypeKind::Vector:
      for (uint32_t i = 0; i < t.count; ++i) scalarAt(byteOffset + 4 * i, word + i, t.scalar);
      break;
    case TypeKind::Matrix: {
      uint32_t rows = m.types[t.element].count;
      if (matrixStride == 0) matrixStride = rows * 4;
      for (uint32_t c = 0; c < t.count; ++c)
        for (uint32_t r = 0; r < rows; ++r)
          scalarAt(rowMajor ? byteOffset + r * matrixStride + c * 4
                            : byteOffset + c * matrixStride + r * 4,
                   word + c * rows + r, t.scalar);
      break;
    }
    case TypeKind::Array: {
      uint32_t stride = d_.decoration(typeId, spv::DecorationArrayStride)
                            .value_or(m.types[t.element].words * 4);
      for (uint32_t i = 0; i < t.count; ++i)
        layoutCopies(t.element, byteOffset + i * stride, word + i * m.types[t.element].words,
                     matrixStride, rowMajor, out);
      break;
    }
    case TypeKind::Struct:
      for (uint32_t i = 0; i < t.members.size(); ++i) {
        uint32_t off = d_.memberDecoration(typeId, i, spv::DecorationOffset).value_or(0);
        uint32_t ms = d_.memberDecoration(typeId, i, spv::DecorationMatrixStride).value_or(0);
        bool rm = d_.memberDecoration(typeId, i, spv::DecorationRowMajor).has_value();
        layoutCopies(t.members[i], byteOffset + off, word + t.memberOffsets[i], ms, rm, out);
      }
      break;
    default:
      break;
  }
}

void ModuleDecoder::addBufferVariable(uint32_t varId, uint32_t offset, uint32_t storageClass) {
  Module& m = d_.module();
  uint32_t typeId = m.types[m.typeOfId[varId]].element;
  BufferVariable b;
  b.name = m.names[typeId].empty() ? m.names[varId] : m.names[typeId];
  b.set = d_.decoration(varId, spv::DecorationDescriptorSet).value_or(0);
  b.binding = d_.decoration(varId, spv::DecorationBinding).value_or(0);
  b.storageClass = storageClass;
  b.typeId = typeId;
  b.memoryOffset = offset;
  layoutCopies(typeId, 0, 0, 0, false, b);
  m.buffers.push_back(std::move(b));
}

// Gives image (or image array) v of type typeId its slots in the image table. The words at
// `offset` hold the slot numbers: loading a sampler yields its slot as the handle.
void ModuleDecoder::addImageSlots(ImageVariable v, uint32_t typeId, uint32_t offset) {
  Module& m = d_.module();
  const Type& t = m.types[typeId];
  v.count = t.kind == TypeKind::Array ? t.count : 1;
  v.typeId = t.kind == TypeKind::Array ? t.element : typeId;
  v.firstSlot = m.imageSlots;
  m.imageSlots += v.count;
  std::vector<uint32_t> slots(v.count);
  for (uint32_t i = 0; i < v.count; ++i) slots[i] = v.firstSlot + i;
  m.initialValues.push_back({offset, std::move(slots)});
  m.images.push_back(std::move(v));
}

void ModuleDecoder::addImageVariable(uint32_t varId, uint32_t offset) {
  Module& m = d_.module();
  ImageVariable v;
  v.name = m.names[varId];
  v.set = d_.decoration(varId, spv::DecorationDescriptorSet).value_or(0);
  v.binding = d_.decoration(varId, spv::DecorationBinding).value_or(0);
  addImageSlots(std::move(v), m.types[m.typeOfId[varId]].element, offset);
}

// The samplers inside a struct (in glslang's UniformConstant default uniform block), found
// depth first: an array of structs element by element, an array of samplers as one variable.
void ModuleDecoder::addMemberSamplers(const RawInstruction& var, uint32_t typeId, uint32_t word, std::string& path) {
  Module& m = d_.module();
  const Type& t = m.types[typeId];
  if (!t.holdsOpaque || d_.failed()) return;
  if (isHandle(t) || (t.kind == TypeKind::Array && isHandle(m.types[t.element]))) {
    addMemberSampler(var, typeId, word, path);
    return;
  }
  size_t length = path.size();
  if (t.kind == TypeKind::Array) {
    if (m.imageSlots + t.count > kMaxMemberSamplers) {
      d_.refuse(var, "more than " + std::to_string(kMaxMemberSamplers) + " samplers in structs are not implemented");
      return;
    }
    for (uint32_t i = 0; i < t.count; ++i) {
      path += "[" + std::to_string(i) + "]";
      addMemberSamplers(var, t.element, word + i * m.types[t.element].words, path);
      path.resize(length);
    }
  } else if (t.kind == TypeKind::Struct) {
    for (uint32_t i = 0; i < t.members.size(); ++i) {
      auto name = d_.memberNames.find((uint64_t(typeId) << 32) | i);
      path += (path.empty() ? "" : ".") + (name != d_.memberNames.end() ? name->second : std::to_string(i));
      addMemberSamplers(var, t.members[i], word + t.memberOffsets[i], path);
      path.resize(length);
    }
  }
}

// A sampler inside a struct has no binding of its own: each one takes the next binding after
// the highest in the module, in the order above. frontend/reflection_uniforms.cpp numbers them
// the same way for the pipeline, which binds textures by the (set, binding) reflection gives.
void ModuleDecoder::addMemberSampler(const RawInstruction& var, uint32_t typeId, uint32_t word,
                                     const std::string& path) {
  if (nextMemberSamplerBinding_ == ~0u) {
    nextMemberSamplerBinding_ = 0;
    for (const auto& [id, list] : d_.decorations)
      for (const Decoder::Decoration& dec : list)
        if (dec.kind == spv::DecorationBinding) nextMemberSamplerBinding_ = std::max(nextMemberSamplerBinding_, dec.value + 1);
  }
  ImageVariable v;
  v.name = path;
  v.set = d_.decoration(var.operand(2), spv::DecorationDescriptorSet).value_or(0);
  v.binding = nextMemberSamplerBinding_++;
  uint32_t variableOffset = *d_.staticPointer(var.operand(2));
  addImageSlots(std::move(v), typeId, variableOffset + word * static_cast<uint32_t>(kLanes));
}

void ModuleDecoder::finishInterface() {
  Module& m = d_.module();
  auto byLocation = [](const InterfaceVariable& a, const InterfaceVariable& b) {
    if ((a.builtIn >= 0) != (b.builtIn >= 0)) return a.builtIn < 0;
    return a.builtIn >= 0 ? a.builtIn < b.builtIn : a.location < b.location;
  };
  std::stable_sort(m.inputs.begin(), m.inputs.end(), byLocation);
  std::stable_sort(m.outputs.begin(), m.outputs.end(), byLocation);
}

}  // namespace pipette::interp
