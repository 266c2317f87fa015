// What a compiled shader exposes to the pipeline, read from its SPIR-V words: stage inputs and
// outputs with locations and interpolation, built-ins, uniform blocks flattened to named leaves
// with their byte layout, and samplers with set/binding. Lowered legacy names keep their gl_ name
// as displayName.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/shader_source.hpp"
#include "frontend/uniform_initializers.hpp"

namespace pipette::frontend {

enum class ScalarKind { Float, Int, Uint, Bool, Double, Struct, Opaque, Unknown };
enum class Interpolation { Smooth, Flat, NoPerspective };
enum class SamplerDim { Dim1D, Dim2D, Dim3D, Cube, Rect, Buffer, SubpassData };

const char* scalarKindName(ScalarKind kind);
const char* interpolationName(Interpolation interpolation);
const char* samplerDimName(SamplerDim dim);

struct StageVariable {
  std::string name;          // SPIR-V OpName: "vColor", "pipette_FrontColor", "gl_Position"
  std::string displayName;   // what the student wrote: "vColor", "gl_FrontColor", "gl_Position"
  std::string typeName;      // GLSL spelling: "vec3", "mat3", "vec4[8]"
  ScalarKind scalarKind = ScalarKind::Float;
  int componentCount = 0;    // per location: vec3 -> 3, mat3 -> 3 (one column), float[2] -> 1
  int columns = 1;           // matrix columns, else 1
  int arraySize = 0;         // 0: not an array (arrays of arrays: the product)
  int location = -1;         // -1 for built-ins
  int component = 0;
  int locationCount = 0;     // locations occupied (columns x array size)
  std::string builtIn;       // SPIR-V BuiltIn name ("Position", "FragCoord"); empty for variables
  Interpolation interpolation = Interpolation::Smooth;
  bool centroid = false;
  bool sample = false;
  bool legacy = false;       // a lowered legacy name (see legacy_builtins.hpp)
  bool used = false;         // read or written by the code
  bool explicitLocation = false;  // layout(location = N) in the source (filled by compileShader)
  bool explicitInterpolation = false;  // smooth/flat/noperspective written in the source (ditto)
  int declarationLine = 0;   // where the student declared it (filled by compileShader; 0 = unknown)
  int declarationColumn = 0;
  uint32_t variableId = 0;   // the SPIR-V OpVariable (for gl_PerVertex members, the block)
  int memberIndex = -1;      // member of an interface block such as gl_PerVertex, else -1
};

struct UniformVariable {
  std::string name;          // full name: "uLight.dir", "lights[2].color", "arr" (an array leaf)
  std::string displayName;   // with legacy names restored: "gl_ModelViewProjectionMatrix"
  std::string typeName;      // element type: "vec3", "mat4", "float"
  ScalarKind scalarKind = ScalarKind::Float;
  int componentCount = 1;    // rows: float 1, vec3 3, mat3 3
  int columns = 1;           // matrix columns
  int arraySize = 0;         // 0: not an array
  uint32_t offset = 0;       // bytes from the start of the block
  uint32_t size = 0;         // bytes spanned (arrays: arraySize * arrayStride)
  uint32_t arrayStride = 0;
  uint32_t matrixStride = 0;
  bool rowMajor = false;
  bool relaxedPrecision = false;  // GLSL ES mediump/lowp (SPIR-V RelaxedPrecision); highp: false
  std::string blockName;     // block type name: "gl_DefaultUniformBlock", "Lights"
  int set = 0;
  int binding = 0;
  bool used = false;
};

struct UniformBlock {
  std::string name;          // type name: "gl_DefaultUniformBlock" for loose uniforms
  std::string instanceName;  // "" for the default block and anonymous instances
  int set = 0;
  int binding = 0;
  uint32_t size = 0;         // bytes, up to the end of the last member
  bool defaultBlock = false;
  bool storageBuffer = false;
  bool used = false;
  uint32_t variableId = 0;
};

struct SamplerBinding {
  std::string name;
  std::string displayName;
  std::string typeName;      // "sampler2D", "sampler2DShadow", "isampler3D"
  int set = 0;
  int binding = 0;
  SamplerDim dimension = SamplerDim::Dim2D;
  bool shadow = false;
  bool arrayed = false;
  bool multisampled = false;
  int arraySize = 0;         // uniform sampler2D tex[4] -> 4
  ScalarKind resultKind = ScalarKind::Float;
  bool used = false;
  uint32_t variableId = 0;
};

struct Reflection {
  ShaderStage stage = ShaderStage::Vertex;
  std::string entryPoint;
  std::string sourceFile;               // from OpSource / OpString
  std::vector<StageVariable> inputs;    // user, legacy and built-in inputs
  std::vector<StageVariable> outputs;
  std::vector<std::string> builtInsUsed;  // GLSL names of the built-ins the code reads or writes
  std::vector<UniformBlock> blocks;
  std::vector<UniformVariable> uniforms;  // leaves of every block, block by block
  std::vector<SamplerBinding> samplers;
  std::vector<UniformInitializer> uniformInitializers;  // `uniform T x = value;` (UniformData applies them)
  bool originUpperLeft = false;         // fragment: gl_FragCoord origin mode in the SPIR-V
  bool earlyFragmentTests = false;
  bool depthReplacing = false;

  const StageVariable* findInput(std::string_view name) const;   // by name or displayName
  const StageVariable* findOutput(std::string_view name) const;
  const UniformVariable* findUniform(std::string_view name) const;
  const UniformBlock* findBlock(std::string_view name) const;     // by type or instance name
  const SamplerBinding* findSampler(std::string_view name) const;
};

// Reflection of a (validated) module. Malformed words give an empty reflection, never a crash.
Reflection reflectSpirv(std::span<const uint32_t> words);

// The GLSL name of a SPIR-V BuiltIn ("FragCoord" -> "gl_FragCoord"; VertexIndex -> gl_VertexID).
std::string builtInGlslName(std::string_view spirvBuiltIn);

// A readable multi-line listing (`pipette compile --reflect`).
std::string formatReflection(const Reflection& reflection);

}  // namespace pipette::frontend
