// The decoded, immutable form of one SPIR-V shader module (design decision 3): types,
// constants, variables with their place in a batch's register file, functions as blocks in
// structured order, and a dense instruction array with operands resolved to register offsets.
// Built once by decodeModule() (decode.cpp); executed many times by Batch (batch.hpp).
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "interpreter/image_interface.hpp"
#include "interpreter/lanes.hpp"

namespace pipette::interp {

enum class Stage : uint8_t { Vertex, Fragment };
enum class ScalarKind : uint8_t { None, Bool, Int, UInt, Float };
enum class Interpolation : uint8_t { Smooth, Flat, NoPerspective };

enum class TypeKind : uint8_t {
  Void, Bool, Int, Float, Vector, Matrix, Array, RuntimeArray, Struct, Pointer, Function,
  Image, Sampler, SampledImage,
};

struct Type {
  TypeKind kind = TypeKind::Void;
  ScalarKind scalar = ScalarKind::None;  // leaf scalar of scalars, vectors, matrices, arrays of them
  uint32_t words = 0;         // flattened 32-bit components (a mat4 is 16, a struct the sum)
  uint32_t element = 0;       // vector/matrix/array element type, pointer pointee
  uint32_t count = 0;         // vector size, matrix columns, array length
  uint32_t storageClass = 0;  // pointers
  std::vector<uint32_t> members;        // struct member type ids
  std::vector<uint32_t> memberOffsets;  // struct member offsets in flattened words
  // an image or sampler handle, or an array or struct holding one (a sampler in a struct)
  bool holdsOpaque = false;
  // images
  ImageDim dim = ImageDim::Dim2D;
  bool depthImage = false, arrayed = false, multisampled = false;
};

// A stage input or output, one per location-bearing variable or built-in (gl_PerVertex
// members are listed one by one). Its data lives in the batch at memoryOffset:
// component c of lane l is word memoryOffset + c*kLanes + l.
struct InterfaceVariable {
  std::string name;
  int32_t location = -1;    // -1 for built-ins
  uint32_t component = 0;
  int32_t builtIn = -1;     // spv::BuiltIn, or -1
  Interpolation interpolation = Interpolation::Smooth;
  bool centroid = false, sample = false;
  ScalarKind scalar = ScalarKind::Float;
  uint32_t typeId = 0;
  uint32_t words = 0;
  uint32_t memoryOffset = 0;
  // Locations this variable occupies: arrays and matrices take one location per element or
  // column, each `words` wide, starting at memoryOffset + firstWord*kLanes.
  struct Slot { int32_t location; uint32_t firstWord; uint32_t words; };
  std::vector<Slot> slots;
};

// A Uniform/StorageBuffer/PushConstant variable: the host supplies bytes in the layout the
// module's Offset/ArrayStride/MatrixStride decorations give; Batch unpacks them.
struct BufferVariable {
  std::string name;       // block name (e.g. gl_DefaultUniformBlock)
  uint32_t set = 0, binding = 0;
  uint32_t storageClass = 0;
  uint32_t typeId = 0;
  uint32_t memoryOffset = 0;
  uint32_t byteSize = 0;  // extent of the decorated layout
  struct Copy { uint32_t byteOffset; uint32_t word; ScalarKind scalar; };
  std::vector<Copy> copies;  // one per flattened word: where its bytes are in the buffer
};

// A sampler (or image) variable in UniformConstant storage; arrays take `count` slots. A sampler
// member of a struct in glslang's UniformConstant default uniform block is one too, named by
// its GLSL path ("s.tex", "lights[1].shadowMap") and given a binding of its own (see
// decode_variables.cpp).
struct ImageVariable {
  std::string name;
  uint32_t set = 0, binding = 0;
  uint32_t count = 1;
  uint32_t firstSlot = 0;  // index into Batch's image table
  uint32_t typeId = 0;
};

namespace debug { class DebugInfo; }  // interpreter/debug/debug_info.hpp

struct Instruction;
class ExecState;
using Handler = void (*)(ExecState&, const Instruction&);

// One decoded instruction. Operand fields hold register-file word offsets (or immediates,
// per handler); variable-length operand lists live in Module::extra.
struct Instruction {
  Handler handler = nullptr;
  uint32_t result = 0;
  uint32_t a = 0, b = 0, c = 0, d = 0;
  uint32_t n = 0;          // words in the result (per lane), or the handler's count
  uint32_t extra = 0;      // index into Module::extra
  uint32_t extraCount = 0;
  uint16_t opcode = 0;
  uint16_t aux = 0;        // handler-specific small immediate (ext-inst number, ...)
  uint32_t sourceLine = 0; // index into Module::lines (0 = unknown)
  uint32_t resultId = 0;   // the SPIR-V id this instruction defines (debugger, traces)
};

struct SourceLine {
  uint32_t fileIndex = 0;  // into Module::sourceFiles
  uint32_t line = 0;
  uint32_t column = 0;
};

// A basic block: its non-terminator instructions, then exactly one terminator.
struct Block {
  uint32_t labelId = 0;
  uint32_t firstInstruction = 0;
  uint32_t instructionCount = 0;  // including the terminator, which is last
  uint32_t mergeBlock = ~0u;      // structured merge (function-relative block index), if a header
  uint32_t continueBlock = ~0u;   // loop headers only
};

// How a call hands an argument to a parameter: its value copied into the parameter's register
// (a by-value parameter, or a pointer parameter the callee only reads, whose register is then
// the home of a copy of what the argument points at: decode_parameters.cpp), or its address.
enum class ParameterPassing : uint8_t { Value, Home, Pointer };

struct Function {
  uint32_t id = 0;
  std::string name;
  uint32_t firstBlock = 0;  // into Module::blocks; block 0 of the function is its entry
  uint32_t blockCount = 0;
  std::vector<uint32_t> parameterRegs;  // one per OpFunctionParameter
  std::vector<ParameterPassing> parameterPassing;
  std::vector<uint32_t> parameterWords;  // words copied in (Value, Home) or 1 (Pointer)
  uint32_t returnReg = ~0u;
  uint32_t returnWords = 0;
};

// Edge copies for OpPhi: when lanes take an edge, dst <- src for `words` words.
struct PhiCopy { uint32_t dst, src, words; };

struct ModuleLoadError {
  std::string message;  // names the opcode or capability that is refused
  SourceLine where;     // the source line of the offending instruction, when known
};

class Module {
 public:
  Stage stage = Stage::Fragment;
  std::string entryName;
  uint32_t entryFunction = 0;  // index into functions

  std::vector<Type> types;  // indexed by SPIR-V id (only type ids are meaningful)
  std::vector<std::string> names;  // OpName by id
  std::vector<Instruction> instructions;
  std::vector<Block> blocks;
  std::vector<Function> functions;
  std::vector<uint32_t> extra;
  std::vector<PhiCopy> phiCopies;
  std::vector<SourceLine> lines;  // [0] is "unknown"
  std::vector<std::string> sourceFiles;

  std::vector<InterfaceVariable> inputs, outputs;
  std::vector<BufferVariable> buffers;
  std::vector<ImageVariable> images;
  uint32_t imageSlots = 0;

  // Register file: every SSA value, constant and variable has a word offset into one array.
  uint32_t registerWords = 0;
  std::vector<uint32_t> regOf;      // by id; ~0u where the id has no register
  std::vector<uint32_t> typeOfId;   // result type by id
  // Constants and the initial contents of variables, broadcast into every lane at batch setup.
  struct Init { uint32_t reg; std::vector<uint32_t> words; };
  std::vector<Init> initialValues;
  // Reset before every run, so no value leaks from one batch to the next (decision 7):
  // outputs and function-local memory to zero, private variables to their initializers.
  std::vector<Init> perRunInit;

  // What the debugger needs from the decoder: variables, their types and registers, each
  // instruction's function, block, operands and memory access, the line table.
  std::shared_ptr<const debug::DebugInfo> debugInfo;

  bool writesFragDepth = false;
  bool usesDiscard = false;
  bool usesDerivatives = false;
  bool originUpperLeft = false;
  bool earlyFragmentTests = false;

  const Type& type(uint32_t id) const { return types[id]; }
  const Function& entry() const { return functions[entryFunction]; }
  const InterfaceVariable* findInput(std::string_view name) const;
  const InterfaceVariable* findOutput(std::string_view name) const;
  const InterfaceVariable* findBuiltIn(bool output, int32_t builtIn) const;
  // "file:line" for messages, or "" when the module has no line information.
  std::string describeLine(uint32_t lineIndex) const;
};

// Decodes and validates-for-execution a SPIR-V binary. Refuses, with a message naming the
// opcode or capability and its source line, anything the interpreter does not implement.
struct DecodeResult {
  std::shared_ptr<const Module> module;
  std::optional<ModuleLoadError> error;
};
DecodeResult decodeModule(std::span<const uint32_t> words);

}  // namespace pipette::interp
