// Reflection from SPIR-V: interface variables (gl_PerVertex-style blocks split into members),
// uniform blocks flattened by walking struct members with their Offset/ArrayStride/MatrixStride
// decorations, and sampled images. Type names are spelled the GLSL way.
#include "frontend/reflection.hpp"

#include <algorithm>

#include "frontend/legacy_builtins.hpp"
#include "frontend/spirv_info.hpp"
#include "frontend/spirv_types.hpp"
#include "frontend/reflection_uniforms.hpp"

namespace pipette::frontend {

namespace {

const struct {
  spv::BuiltIn value;
  const char* name;
} kBuiltInNames[] = {
    {spv::BuiltInPosition, "Position"},           {spv::BuiltInPointSize, "PointSize"},
    {spv::BuiltInClipDistance, "ClipDistance"},   {spv::BuiltInCullDistance, "CullDistance"},
    {spv::BuiltInVertexId, "VertexId"},           {spv::BuiltInInstanceId, "InstanceId"},
    {spv::BuiltInPrimitiveId, "PrimitiveId"},     {spv::BuiltInLayer, "Layer"},
    {spv::BuiltInViewportIndex, "ViewportIndex"}, {spv::BuiltInFragCoord, "FragCoord"},
    {spv::BuiltInPointCoord, "PointCoord"},       {spv::BuiltInFrontFacing, "FrontFacing"},
    {spv::BuiltInSampleId, "SampleId"},           {spv::BuiltInSamplePosition, "SamplePosition"},
    {spv::BuiltInSampleMask, "SampleMask"},       {spv::BuiltInFragDepth, "FragDepth"},
    {spv::BuiltInHelperInvocation, "HelperInvocation"},
    {spv::BuiltInVertexIndex, "VertexIndex"},     {spv::BuiltInInstanceIndex, "InstanceIndex"},
    {spv::BuiltInBaseVertex, "BaseVertex"},       {spv::BuiltInBaseInstance, "BaseInstance"},
    {spv::BuiltInDrawIndex, "DrawIndex"}};

std::string builtInName(uint32_t value) {
  for (const auto& entry : kBuiltInNames)
    if (value == uint32_t(entry.value)) return entry.name;
  return "BuiltIn" + std::to_string(value);
}

void fillInterpolation(const DecorationMap* d, StageVariable& v) {
  if (!d) return;
  if (d->count(spv::DecorationFlat)) v.interpolation = Interpolation::Flat;
  if (d->count(spv::DecorationNoPerspective)) v.interpolation = Interpolation::NoPerspective;
  v.centroid = d->count(spv::DecorationCentroid) > 0;
  v.sample = d->count(spv::DecorationSample) > 0;
  if (auto it = d->find(spv::DecorationBuiltIn); it != d->end() && !it->second.empty()) v.builtIn = builtInName(it->second[0]);
  if (auto it = d->find(spv::DecorationLocation); it != d->end() && !it->second.empty()) v.location = static_cast<int>(it->second[0]);
  if (auto it = d->find(spv::DecorationComponent); it != d->end() && !it->second.empty()) v.component = static_cast<int>(it->second[0]);
}

StageVariable describeVariable(const SpirvInfo& info, uint32_t typeId, std::string name, const DecorationMap* decorations) {
  StageVariable v;
  std::vector<uint32_t> sizes;
  TypeLeaf leaf = leafOf(info, stripArrays(info, typeId, sizes));
  v.name = std::move(name);
  v.displayName = v.builtIn.empty() ? legacyDisplayName(v.name) : v.name;
  v.legacy = findLegacyByLoweredName(v.name) != nullptr;
  v.typeName = leaf.typeName + arraySuffix(sizes);
  v.scalarKind = leaf.kind;
  v.componentCount = leaf.components;
  v.columns = leaf.columns;
  int elements = 1;
  for (uint32_t n : sizes) elements *= static_cast<int>(std::max<uint32_t>(n, 1));
  v.arraySize = sizes.empty() ? 0 : elements;
  v.locationCount = leaf.columns * elements;
  fillInterpolation(decorations, v);
  if (!v.builtIn.empty()) v.displayName = builtInGlslName(v.builtIn), v.location = -1;
  return v;
}

const DecorationMap* decorationsOf(const SpirvInfo& info, uint32_t id) {
  auto it = info.decorations.find(id);
  return it == info.decorations.end() ? nullptr : &it->second;
}

// Locations a value of this type takes as an interface variable (GLSL 4.4 4.4.1: one per
// scalar or vector, per matrix column, per array element, struct members added up).
int locationsOf(const SpirvInfo& info, uint32_t typeId) {
  const SpirvType* t = info.type(typeId);
  if (!t) return 1;
  if (t->op == spv::OpTypeArray) return static_cast<int>(std::max<uint32_t>(t->count, 1)) * locationsOf(info, t->element);
  if (t->op == spv::OpTypeMatrix) return static_cast<int>(t->count);
  if (t->op == spv::OpTypeStruct) {
    int n = 0;
    for (uint32_t m : t->members) n += locationsOf(info, m);
    return n;
  }
  return 1;
}

// A user interface block (`out Blk { ... } ifc[2];`, GLSL 1.50 4.3.7), one entry per member
// and element, named "Blk.member" / "Blk[1].member": blocks match between stages by block
// name, not instance name, and a member may share its name with a loose varying. Members
// take consecutive locations from the block's (or their own explicit one), as the
// interpreter lays them out.
void addUserBlock(const SpirvInfo& info, const SpirvVariable& var, uint32_t blockType, uint32_t elements,
                  std::vector<StageVariable>& out) {
  const SpirvType* t = info.type(blockType);
  const DecorationMap* varDecorations = decorationsOf(info, var.id);
  int next = -1;
  if (const auto* l = info.decoration(var.id, spv::DecorationLocation); l && !l->empty()) next = static_cast<int>((*l)[0]);
  const bool used = info.usedVariables.count(var.id) > 0;
  auto members = info.usedMembers.find(var.id);
  const std::string blockName = info.name(blockType);
  for (uint32_t e = 0; e < std::max<uint32_t>(elements, 1); ++e)
    for (uint32_t m = 0; m < t->members.size(); ++m) {
      auto md = info.memberDecorations.find({blockType, m});
      StageVariable v = describeVariable(info, t->members[m], info.memberName(blockType, m),
                                         md == info.memberDecorations.end() ? nullptr : &md->second);
      if (v.interpolation == Interpolation::Smooth) {  // a qualifier on the whole block
        StageVariable whole;
        fillInterpolation(varDecorations, whole);
        v.interpolation = whole.interpolation;
      }
      v.name = blockName + (elements ? "[" + std::to_string(e) + "]" : "") + "." + v.name;
      v.displayName = v.name;
      v.locationCount = locationsOf(info, t->members[m]);  // struct members count in full
      if (v.location < 0) v.location = next;
      if (v.location >= 0) next = v.location + v.locationCount;
      v.variableId = var.id, v.memberIndex = static_cast<int>(m);
      v.used = used && (members == info.usedMembers.end() || members->second.count(m));
      out.push_back(std::move(v));
    }
}

// One interface variable; an interface block (gl_PerVertex) contributes one entry per member.
void addInterfaceVariable(const SpirvInfo& info, const SpirvVariable& var, std::vector<StageVariable>& out) {
  const SpirvType* pointer = info.type(var.pointerType);
  if (!pointer) return;
  uint32_t typeId = pointer->element;
  const SpirvType* t = info.type(typeId);
  bool used = info.usedVariables.count(var.id) > 0;
  auto userBlock = [&](uint32_t id) {
    const SpirvType* b = info.type(id);
    return b && b->op == spv::OpTypeStruct && !b->members.empty() && info.decoration(id, spv::DecorationBlock) &&
           !info.memberDecoration(id, 0, spv::DecorationBuiltIn);
  };
  if (userBlock(typeId)) return addUserBlock(info, var, typeId, 0, out);
  if (t && t->op == spv::OpTypeArray && t->count > 0 && userBlock(t->element))
    return addUserBlock(info, var, t->element, t->count, out);
  if (t && t->op == spv::OpTypeStruct && info.decoration(typeId, spv::DecorationBlock)) {
    auto members = info.usedMembers.find(var.id);
    for (uint32_t m = 0; m < t->members.size(); ++m) {
      auto md = info.memberDecorations.find({typeId, m});
      StageVariable v = describeVariable(info, t->members[m], info.memberName(typeId, m),
                                         md == info.memberDecorations.end() ? nullptr : &md->second);
      v.variableId = var.id, v.memberIndex = static_cast<int>(m);
      v.used = used && (members == info.usedMembers.end() || members->second.count(m));
      out.push_back(std::move(v));
    }
    return;
  }
  StageVariable v = describeVariable(info, typeId, info.name(var.id), decorationsOf(info, var.id));
  v.variableId = var.id;
  v.used = used;
  out.push_back(std::move(v));
}

}  // namespace

std::string builtInGlslName(std::string_view b) {
  if (b == "VertexIndex" || b == "VertexId") return "gl_VertexID";
  if (b == "InstanceIndex" || b == "InstanceId") return "gl_InstanceID";
  if (b == "PrimitiveId") return "gl_PrimitiveID";
  if (b == "SampleId") return "gl_SampleID";
  return "gl_" + std::string(b);
}

Reflection reflectSpirv(std::span<const uint32_t> words) {
  Reflection r;
  SpirvInfo info(words);
  if (!info.valid) return r;
  r.stage = info.executionModel == 4 ? ShaderStage::Fragment : ShaderStage::Vertex;
  r.entryPoint = info.entryPointName;
  r.sourceFile = info.sourceFile;
  r.originUpperLeft = info.executionModes.count(7) > 0;
  r.earlyFragmentTests = info.executionModes.count(9) > 0;
  r.depthReplacing = info.executionModes.count(12) > 0;
  for (const SpirvVariable& var : info.variables) {
    if (std::find(info.interface.begin(), info.interface.end(), var.id) == info.interface.end()) continue;
    if (var.storageClass == spv::StorageClassInput) addInterfaceVariable(info, var, r.inputs);
    if (var.storageClass == spv::StorageClassOutput) addInterfaceVariable(info, var, r.outputs);
  }
  for (const auto* list : {&r.inputs, &r.outputs})
    for (const StageVariable& v : *list)
      if (!v.builtIn.empty() && v.used) r.builtInsUsed.push_back(v.displayName);
  addSamplers(info, r);
  addUniformBlocks(info, r);  // after the sampler variables: samplers inside structs follow them
  return r;
}

namespace {

template <typename T>
const T* findByName(const std::vector<T>& list, std::string_view name) {
  for (const T& v : list)
    if (v.name == name) return &v;
  for (const T& v : list)
    if (v.displayName == name) return &v;
  return nullptr;
}

}  // namespace

const StageVariable* Reflection::findInput(std::string_view name) const { return findByName(inputs, name); }
const StageVariable* Reflection::findOutput(std::string_view name) const { return findByName(outputs, name); }
const UniformVariable* Reflection::findUniform(std::string_view name) const { return findByName(uniforms, name); }
const SamplerBinding* Reflection::findSampler(std::string_view name) const { return findByName(samplers, name); }

const UniformBlock* Reflection::findBlock(std::string_view name) const {
  for (const UniformBlock& b : blocks)
    if (b.name == name || (!b.instanceName.empty() && b.instanceName == name)) return &b;
  return nullptr;
}

const char* scalarKindName(ScalarKind kind) {
  static const char* kNames[] = {"float", "int", "uint", "bool", "double", "struct", "opaque", "unknown"};
  return kNames[static_cast<int>(kind)];
}

const char* interpolationName(Interpolation i) {
  return i == Interpolation::Flat ? "flat" : i == Interpolation::NoPerspective ? "noperspective" : "smooth";
}

const char* samplerDimName(SamplerDim dim) {
  static const char* kNames[] = {"1D", "2D", "3D", "Cube", "Rect", "Buffer", "SubpassData"};
  return kNames[static_cast<int>(dim)];
}

}  // namespace pipette::frontend
