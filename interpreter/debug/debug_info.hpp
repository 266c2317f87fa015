// The debug side table (design decision 5): what the debugger needs from the decoder, built
// once at decode time and kept with the Module (Module::debugInfo). The variables the student
// declared, with their GLSL types and where their values live in a batch's register file;
// each decoded instruction's function, block, SPIR-V operands and memory access; and the
// line table that binds a breakpoint to an instruction that is actually executed.
//
// Scopes. SPIR-V from glslang 12 has no lexical scopes (its setDebugInfo crashes, and
// NonSemantic debug info is not there), and every OpVariable of a function sits in its entry
// block. A local's scope is reconstructed from structured control flow: the innermost
// selection or loop construct that contains every block referring to it (a loop's init
// variable, `for (int i = 0; ...)`, belongs to its loop). Two locals with the same name (a `t`
// shadowing another in a nested block) are both listed with their declaring line; where both
// are in scope the one of the inner construct is the one the name means (see scopeOf and
// Recording::resolveName), and the other can be named `t@LINE`.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "interpreter/debug/glsl_type.hpp"

namespace pipette::interp::debug {

enum class VariableRole : uint8_t { Local, Parameter, Global, Input, Output, Uniform, Sampler };

struct Variable {
  uint32_t id = 0;          // SPIR-V id of the OpVariable or OpFunctionParameter (a member of
                            // an unnamed block, like a loose uniform, has its block's id)
  std::string name;         // as the student wrote it: "t", "uLightDir", "gl_FragCoord"
  GlslType type;
  VariableRole role = VariableRole::Local;
  uint32_t storageClass = 0;  // spv::StorageClass
  int32_t function = -1;      // Module::functions index for locals and parameters, else -1
  // Register: component c of lane l is register word reg + c*kLanes + l. PointerParameter
  // (an `in`/`out`/`inout` parameter, passed by glslang as a pointer): register `reg` holds,
  // per lane, the register word address of the argument's component 0.
  enum class Home : uint8_t { Register, PointerParameter } home = Home::Register;
  uint32_t reg = 0;
  uint32_t declarationLine = 0;  // Module::lines index of its first reference; 0 if unknown
  // Function-relative block range [scopeBegin, scopeEnd) in which the name is visible (the
  // whole function for parameters; unused for globals).
  uint32_t scopeBegin = 0, scopeEnd = ~0u;
  bool temporary = false;    // made by the compiler (argument copies, ?: results): not shown
  bool initialized = false;  // defined when the invocation starts (inputs, uniforms, samplers,
                             // globals with an initializer, parameters)
};

// A register range an instruction reads or writes: Static, the words at `reg` (inside a
// variable); Dynamic, through the pointer register `reg` (one address per lane).
struct MemoryAccess {
  enum class Kind : uint8_t { None, Static, Dynamic } kind = Kind::None;
  uint32_t reg = 0;
  uint32_t words = 0;
};

struct InstructionInfo {
  uint32_t function = 0;   // Module::functions index
  uint32_t block = 0;      // function-relative block index
  uint16_t opcode = 0;     // the SPIR-V instruction it came from
  uint16_t extInstruction = 0;  // GLSL.std.450 instruction number, for OpExtInst
  uint32_t firstOperand = 0, operandCount = 0;  // its value operands' ids, in DebugInfo::operands
  MemoryAccess read, write;
};

struct FunctionInfo {
  std::string name;             // GLSL name: "shade" (not glslang's "shade(vf3;")
  GlslType returnType;          // Kind::Void for a void function
  uint32_t declarationLine = 0; // Module::lines index of the definition
  std::vector<uint32_t> parameters;  // variable indices, in order
  std::vector<uint32_t> locals;      // variable indices
};

// Where a breakpoint on a line stops: the line of the first instruction that is executed at
// or after it (as gdb moves a breakpoint from a line without code), and the instructions
// that begin that line.
struct BreakpointBinding {
  bool bound = false;
  uint32_t file = 0, line = 0;
  std::vector<uint32_t> instructions;
};

class DebugInfo {
 public:
  std::vector<Variable> variables;
  std::vector<FunctionInfo> functions;            // parallel to Module::functions
  std::vector<InstructionInfo> instructions;      // parallel to Module::instructions
  std::vector<uint32_t> operands;                 // operand ids, see InstructionInfo
  std::unordered_map<uint32_t, uint32_t> variableOfId;  // SPIR-V id -> variable index
  // Struct member names by (struct type id << 32 | member index), from OpMemberName.
  std::unordered_map<uint64_t, std::string> memberNames;
  GlslType typeOf(const Module& m, uint32_t typeId) const { return glslTypeOf(m, typeId, memberNames); }
  // SSA values that are loads of (part of) a variable: id -> (variable, word offset, words).
  struct LoadSource { uint32_t variable, offset, words; };
  std::unordered_map<uint32_t, LoadSource> loadedFrom;

  // The variable whose register range holds register word `address` (any lane's view of
  // component 0 counts), and the word within it; nullptr if none does.
  const Variable* variableAt(uint32_t address, uint32_t* word = nullptr) const;
  int32_t indexOf(const Variable* v) const { return v ? int32_t(v - variables.data()) : -1; }
  // Whether variable `v` is visible in `function` at function-relative block `block`.
  bool inScope(const Variable& v, uint32_t function, uint32_t block) const;

  // Lines and breakpoints. `file` indexes Module::sourceFiles.
  int32_t findFile(const Module& m, std::string_view path) const;  // exact, then by file name
  BreakpointBinding bindBreakpoint(uint32_t file, uint32_t line) const;
  std::vector<uint32_t> linesWithCode(uint32_t file) const;  // sorted, unique

  // Filled by the decoder (decode_debug_info.cpp).
  struct Range { uint32_t begin, end, variable; };
  std::vector<Range> ranges;  // register ranges of Register-home variables, sorted, disjoint
  struct LineEntry { uint32_t file, line, instruction; };
  std::vector<LineEntry> lineTable;  // sorted by (file, line, instruction)
};

}  // namespace pipette::interp::debug
