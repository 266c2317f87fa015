// Flattening a block: struct members by their Offset, arrays of structs (and arrays of arrays)
// element by element at ArrayStride, and leaves (scalars, vectors, matrices, arrays of those)
// with their strides. MatrixStride and RowMajor are member decorations of the enclosing struct.
// Samplers inside structs (glslang keeps such a default block in UniformConstant storage) are
// listed with the samplers, each with a binding of its own.
#include "frontend/reflection_uniforms.hpp"

#include <algorithm>

#include "frontend/legacy_builtins.hpp"
#include "frontend/spirv_types.hpp"

namespace pipette::frontend {

namespace {

uint32_t literalOr(const std::vector<uint32_t>* operands, uint32_t fallback) {
  return operands && !operands->empty() ? (*operands)[0] : fallback;
}

struct MemberLayout {
  uint32_t matrixStride = 0;
  bool rowMajor = false;
  bool relaxedPrecision = false;
};

bool isHandle(const SpirvType* t) {
  return t && (t->op == spv::OpTypeImage || t->op == spv::OpTypeSampler || t->op == spv::OpTypeSampledImage);
}

// As the student wrote it: legacy names restored, and members the frontend renamed for being
// later keywords or Vulkan type names (`sampler` -> `pipette_sampler`) without the prefix.
// Only those renames put pipette_ after a '.'; legacy names are whole variables.
std::string uniformDisplayName(const std::string& name) {
  std::string out = legacyDisplayName(name);
  for (size_t at = out.find(".pipette_"); at != std::string::npos; at = out.find(".pipette_", at + 1))
    out.erase(at + 1, 8);
  return out;
}

// The samplers inside structs: there is no Binding to read, so they take the bindings after
// the highest in the module, one per sampler (or array of samplers) in member order, arrays of
// structs element by element. interpreter/decode_variables.cpp (addMemberSamplers) numbers
// them the same way; the pipeline binds textures by these numbers.
struct MemberSamplers {
  std::vector<SamplerBinding>& out;
  uint32_t nextBinding = 0;
};

uint32_t firstFreeBinding(const SpirvInfo& info) {
  uint32_t next = 0;
  for (const auto& [id, decorations] : info.decorations)
    if (auto it = decorations.find(spv::DecorationBinding); it != decorations.end() && !it->second.empty())
      next = std::max(next, it->second[0] + 1);
  return next;
}

class BlockFlattener {
 public:
  BlockFlattener(const SpirvInfo& info, const UniformBlock& block, std::vector<UniformVariable>& out,
                 MemberSamplers& samplers)
      : info_(info), block_(block), out_(out), samplers_(samplers) {}

  void flatten(uint32_t typeId, const std::string& name, uint32_t offset, MemberLayout layout, bool used, int depth) {
    const SpirvType* t = info_.type(typeId);
    if (!t || depth > 32) return;
    if (isHandle(t)) return addSampler(typeId, name, 0, used);
    if (t->op == spv::OpTypeArray || t->op == spv::OpTypeRuntimeArray) {
      uint32_t stride = literalOr(info_.decoration(typeId, spv::DecorationArrayStride), 0);
      const SpirvType* element = info_.type(t->element);
      if (isHandle(element)) return addSampler(t->element, name, t->count, used);
      bool expand = element && (element->op == spv::OpTypeStruct || element->op == spv::OpTypeArray);
      if (!expand) return addLeaf(t->element, name, offset, layout, used, t->count, stride);
      for (uint32_t k = 0; k < t->count && k < 4096; ++k)
        flatten(t->element, name + "[" + std::to_string(k) + "]", offset + k * stride, layout, used, depth + 1);
      return;
    }
    if (t->op == spv::OpTypeStruct) {
      for (uint32_t m = 0; m < t->members.size(); ++m) {
        uint32_t memberOffset = literalOr(info_.memberDecoration(typeId, m, spv::DecorationOffset), 0);
        MemberLayout ml{literalOr(info_.memberDecoration(typeId, m, spv::DecorationMatrixStride), 0),
                        info_.memberDecoration(typeId, m, spv::DecorationRowMajor) != nullptr,
                        info_.memberDecoration(typeId, m, spv::DecorationRelaxedPrecision) != nullptr};
        std::string memberName = info_.memberName(typeId, m);
        flatten(t->members[m], name.empty() ? memberName : name + "." + memberName, offset + memberOffset, ml, used,
                depth + 1);
      }
      return;
    }
    addLeaf(typeId, name, offset, layout, used, 0, 0);
  }

 private:
  void addLeaf(uint32_t typeId, const std::string& name, uint32_t offset, MemberLayout layout, bool used,
               uint32_t arraySize, uint32_t arrayStride) {
    TypeLeaf leaf = leafOf(info_, typeId);
    const SpirvType* t = info_.type(typeId);
    uint32_t scalarBytes = leaf.kind == ScalarKind::Double ? 8 : 4;
    UniformVariable u;
    u.name = name;
    u.displayName = uniformDisplayName(name);
    u.typeName = leaf.typeName;
    u.scalarKind = leaf.kind;
    u.componentCount = leaf.components;
    u.columns = leaf.columns;
    u.arraySize = static_cast<int>(arraySize);
    u.offset = offset;
    u.arrayStride = arrayStride;
    bool matrix = t && t->op == spv::OpTypeMatrix;
    u.matrixStride = matrix ? layout.matrixStride : 0;
    u.rowMajor = matrix && layout.rowMajor;
    u.relaxedPrecision = layout.relaxedPrecision;
    uint32_t elementSize = matrix ? layout.matrixStride * static_cast<uint32_t>(u.rowMajor ? leaf.components : leaf.columns)
                                  : scalarBytes * static_cast<uint32_t>(leaf.components);
    u.size = arraySize > 0 ? arraySize * arrayStride : elementSize;
    u.blockName = block_.name;
    u.set = block_.set, u.binding = block_.binding;
    u.used = used;
    out_.push_back(std::move(u));
  }

  // Image and separate-sampler members take a binding too (the interpreter gives them slots)
  // but only sampled images are listed: GLSL for OpenGL has no others in structs.
  void addSampler(uint32_t typeId, const std::string& name, uint32_t arraySize, bool used) {
    uint32_t binding = samplers_.nextBinding++;
    const SpirvType* sampled = info_.type(typeId);
    const SpirvType* image = sampled && sampled->op == spv::OpTypeSampledImage ? info_.type(sampled->element) : nullptr;
    if (!image) return;
    SamplerBinding s;
    s.name = name;
    s.displayName = uniformDisplayName(name);
    s.typeName = samplerTypeName(info_, *image) + (arraySize ? "[" + std::to_string(arraySize) + "]" : "");
    s.set = block_.set;
    s.binding = static_cast<int>(binding);
    s.dimension = static_cast<SamplerDim>(std::min<uint32_t>(image->dim, 6));
    s.shadow = image->depth == 1;
    s.arrayed = image->arrayed != 0;
    s.multisampled = image->multisampled != 0;
    s.arraySize = static_cast<int>(arraySize);
    s.resultKind = scalarKindOf(info_, image->element);
    s.used = used;
    s.variableId = block_.variableId;
    samplers_.out.push_back(std::move(s));
  }

  const SpirvInfo& info_;
  const UniformBlock& block_;
  std::vector<UniformVariable>& out_;
  MemberSamplers& samplers_;
};

bool isBlockVariable(const SpirvInfo& info, const SpirvVariable& var, uint32_t& structType, bool& storage) {
  const SpirvType* pointer = info.type(var.pointerType);
  if (!pointer) return false;
  structType = pointer->element;
  bool block = info.decoration(structType, spv::DecorationBlock) != nullptr;
  bool bufferBlock = info.decoration(structType, spv::DecorationBufferBlock) != nullptr;
  storage = var.storageClass == spv::StorageClassStorageBuffer || bufferBlock;
  return (var.storageClass == spv::StorageClassUniform && (block || bufferBlock)) ||
         (var.storageClass == spv::StorageClassStorageBuffer && block) ||
         (var.storageClass == spv::StorageClassUniformConstant && block);  // holding samplers in structs
}

}  // namespace

void addUniformBlocks(const SpirvInfo& info, Reflection& r) {
  MemberSamplers samplers{r.samplers, firstFreeBinding(info)};
  for (const SpirvVariable& var : info.variables) {
    uint32_t structType = 0;
    UniformBlock block;
    if (!isBlockVariable(info, var, structType, block.storageBuffer)) continue;
    block.name = info.name(structType);
    block.instanceName = info.name(var.id);
    block.defaultBlock = block.name == "gl_DefaultUniformBlock";
    block.set = static_cast<int>(literalOr(info.decoration(var.id, spv::DecorationDescriptorSet), 0));
    block.binding = static_cast<int>(literalOr(info.decoration(var.id, spv::DecorationBinding), 0));
    block.used = info.usedVariables.count(var.id) > 0;
    block.variableId = var.id;
    const SpirvType* t = info.type(structType);
    if (!t) continue;
    auto usedMembers = info.usedMembers.find(var.id);
    std::string prefix = block.defaultBlock || block.instanceName.empty() ? "" : block.name + ".";
    size_t first = r.uniforms.size();
    BlockFlattener flattener(info, block, r.uniforms, samplers);
    for (uint32_t m = 0; m < t->members.size(); ++m) {
      bool used = block.used && (usedMembers == info.usedMembers.end() || usedMembers->second.count(m) > 0);
      uint32_t offset = literalOr(info.memberDecoration(structType, m, spv::DecorationOffset), 0);
      MemberLayout layout{literalOr(info.memberDecoration(structType, m, spv::DecorationMatrixStride), 0),
                          info.memberDecoration(structType, m, spv::DecorationRowMajor) != nullptr,
                          info.memberDecoration(structType, m, spv::DecorationRelaxedPrecision) != nullptr};
      flattener.flatten(t->members[m], prefix + info.memberName(structType, m), offset, layout, used, 0);
    }
    for (size_t i = first; i < r.uniforms.size(); ++i)
      block.size = std::max(block.size, r.uniforms[i].offset + r.uniforms[i].size);
    r.blocks.push_back(std::move(block));
  }
}

void addSamplers(const SpirvInfo& info, Reflection& r) {
  for (const SpirvVariable& var : info.variables) {
    const SpirvType* pointer = info.type(var.pointerType);
    if (!pointer || var.storageClass != spv::StorageClassUniformConstant) continue;
    std::vector<uint32_t> sizes;
    const SpirvType* sampled = info.type(stripArrays(info, pointer->element, sizes));
    const SpirvType* image = sampled && sampled->op == spv::OpTypeSampledImage ? info.type(sampled->element) : nullptr;
    if (!image) continue;
    SamplerBinding s;
    s.name = info.name(var.id);
    s.displayName = legacyDisplayName(s.name);
    s.typeName = samplerTypeName(info, *image) + arraySuffix(sizes);
    s.set = static_cast<int>(literalOr(info.decoration(var.id, spv::DecorationDescriptorSet), 0));
    s.binding = static_cast<int>(literalOr(info.decoration(var.id, spv::DecorationBinding), 0));
    s.dimension = static_cast<SamplerDim>(std::min<uint32_t>(image->dim, 6));
    s.shadow = image->depth == 1;
    s.arrayed = image->arrayed != 0;
    s.multisampled = image->multisampled != 0;
    s.arraySize = sizes.empty() ? 0 : static_cast<int>(sizes[0]);
    s.resultKind = scalarKindOf(info, image->element);
    s.used = info.usedVariables.count(var.id) > 0;
    s.variableId = var.id;
    r.samplers.push_back(std::move(s));
  }
}

}  // namespace pipette::frontend
