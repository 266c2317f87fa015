// The debug side table built at decode time: every variable the student declared with its
// GLSL type, role and register; shadowed names with their declaring lines and scopes; argument
// copies marked as the compiler's; operands and memory accesses of instructions; breakpoints
// bound to lines that have executed code.
#include <gtest/gtest.h>

#include <spirv/unified1/spirv.hpp>

#include "tests/interpreter/debug/debug_fixture.hpp"

namespace pipette::test {
namespace {

using interp::debug::GlslType;
using interp::debug::MemoryAccess;
using interp::debug::Variable;
using interp::debug::VariableRole;

const char* kShader = R"(#version 330 core
in vec3 vNormal;
out vec4 fragColor;
uniform vec3 uLight;
uniform sampler2D uTexture;
struct Light { vec3 position; vec3 color; };
float gScale = 2.0;
float twice(float a, out float b) {
  b = a * 2.0;
  return a + b;
}
void main() {
  float t = 1.0;
  Light light;
  light.position = vNormal;
  float weights[3];
  weights[1] = t;
  if (vNormal.x > 0.5) {
    float t = 2.0;

    weights[0] = t;
  }
  float q;
  float s = twice(t, q);
  fragColor = vec4(light.position * uLight, s + q + weights[0] + gScale);
}
)";

TEST(DebugInfo, ListsTheStudentsVariablesWithTheirGlslTypesAndRoles) {
  DebugProgram p = compileForDebug(kShader);
  ASSERT_TRUE(p.module);
  const auto& info = p.info();
  struct Expect { const char* name; const char* type; VariableRole role; };
  for (const Expect& e : {Expect{"vNormal", "vec3", VariableRole::Input}, {"fragColor", "vec4", VariableRole::Output},
                          {"uLight", "vec3", VariableRole::Uniform}, {"uTexture", "sampler2D", VariableRole::Sampler},
                          {"gScale", "float", VariableRole::Global}, {"light", "Light", VariableRole::Local},
                          {"weights", "float[3]", VariableRole::Local}, {"q", "float", VariableRole::Local},
                          {"a", "float", VariableRole::Parameter}, {"b", "float", VariableRole::Parameter}}) {
    auto found = variablesNamed(info, e.name);
    ASSERT_EQ(found.size(), 1u) << e.name;
    EXPECT_EQ(found[0]->type.name, e.type) << e.name;
    EXPECT_EQ(found[0]->role, e.role) << e.name;
  }
  const Variable& light = *variablesNamed(info, "light")[0];
  ASSERT_EQ(light.type.kind, GlslType::Kind::Struct);
  EXPECT_EQ(light.type.memberNames, (std::vector<std::string>{"position", "color"}));
  EXPECT_EQ(light.type.members[1].name, "vec3");
  EXPECT_EQ(light.type.memberOffsets[1], 3u);
  // The loose uniform lives inside glslang's default uniform block: its own register range.
  const Variable& uLight = *variablesNamed(info, "uLight")[0];
  uint32_t word = 99;
  EXPECT_EQ(info.variableAt(uLight.reg + 2 * interp::kLanes + 5, &word), &uLight);
  EXPECT_EQ(word, 2u);
  // Parameters: glslang passes them by pointer; the function's GLSL name is kept.
  const Variable& b = *variablesNamed(info, "b")[0];
  EXPECT_EQ(b.home, Variable::Home::PointerParameter);
  ASSERT_GE(b.function, 0);
  EXPECT_EQ(info.functions[b.function].name, "twice");
  EXPECT_EQ(lineNumber(*p.module, info.functions[b.function].declarationLine), 8u);
  EXPECT_EQ(info.functions[b.function].parameters.size(), 2u);
  // Initial values: uniforms and inputs are defined (glslang stores a global's initializer at
  // the start of main, which the recorder sees as a write).
  EXPECT_TRUE(uLight.initialized);
  EXPECT_TRUE(variablesNamed(info, "vNormal")[0]->initialized);
  EXPECT_FALSE(variablesNamed(info, "q")[0]->initialized);
}

TEST(DebugInfo, ArgumentCopiesAreTheCompilersNotTheStudents) {
  DebugProgram p = compileForDebug(kShader);
  ASSERT_TRUE(p.module);
  auto params = variablesNamed(p.info(), "param");
  ASSERT_FALSE(params.empty());
  for (const Variable* v : params) EXPECT_TRUE(v->temporary);
  EXPECT_FALSE(variablesNamed(p.info(), "q")[0]->temporary);
}

// Two `t`s: the outer one (line 13) is visible in the whole of main, the inner one (line 19)
// only inside the if; there the inner one's scope is the narrower.
TEST(DebugInfo, ShadowedNamesKeepTheirDeclaringLinesAndScopes) {
  DebugProgram p = compileForDebug(kShader);
  ASSERT_TRUE(p.module);
  auto ts = variablesNamed(p.info(), "t");
  ASSERT_EQ(ts.size(), 2u);
  const Variable* outer = lineNumber(*p.module, ts[0]->declarationLine) == 13 ? ts[0] : ts[1];
  const Variable* inner = outer == ts[0] ? ts[1] : ts[0];
  EXPECT_EQ(lineNumber(*p.module, outer->declarationLine), 13u);
  EXPECT_EQ(lineNumber(*p.module, inner->declarationLine), 19u);
  const interp::Function& main = p.module->entry();
  EXPECT_EQ(outer->scopeBegin, 0u);
  EXPECT_EQ(outer->scopeEnd, main.blockCount);
  EXPECT_GT(inner->scopeBegin, 0u);
  EXPECT_LT(inner->scopeEnd, main.blockCount);
  // The instruction that stores the inner t is in a block of its scope, and not in block 0.
  const auto& info = p.info();
  bool sawInnerStore = false;
  for (uint32_t k = 0; k < info.instructions.size(); ++k) {
    const auto& in = info.instructions[k];
    if (in.write.kind != MemoryAccess::Kind::Static || info.variableAt(in.write.reg) != inner) continue;
    sawInnerStore = true;
    EXPECT_TRUE(info.inScope(*inner, in.function, in.block));
    EXPECT_TRUE(info.inScope(*outer, in.function, in.block));
    EXPECT_FALSE(info.inScope(*inner, in.function, 0));
  }
  EXPECT_TRUE(sawInnerStore);
}

// A `for` loop's variable belongs to the loop: two loops' `i`s never overlap.
TEST(DebugInfo, ALoopVariableIsScopedToItsLoop) {
  DebugProgram p = compileForDebug(R"(#version 330 core
out vec4 fragColor;
void main() {
  float sum = 0.0;
  for (int i = 0; i < 3; ++i) sum += float(i);
  for (int i = 0; i < 2; ++i) sum -= 1.0;
  fragColor = vec4(sum);
}
)");
  ASSERT_TRUE(p.module);
  auto is = variablesNamed(p.info(), "i");
  ASSERT_EQ(is.size(), 2u);
  EXPECT_TRUE(is[0]->scopeEnd <= is[1]->scopeBegin || is[1]->scopeEnd <= is[0]->scopeBegin)
      << is[0]->scopeBegin << ".." << is[0]->scopeEnd << " and " << is[1]->scopeBegin << ".." << is[1]->scopeEnd;
  const Variable& sum = *variablesNamed(p.info(), "sum")[0];
  EXPECT_EQ(sum.scopeEnd - sum.scopeBegin, p.module->entry().blockCount);
}

// Instructions know their operands' SPIR-V ids and which variable words they read or write;
// a store forwarded into a variable (the composite built in place) is a write of it.
TEST(DebugInfo, InstructionsKnowTheirOperandsAndMemoryAccess) {
  DebugProgram p = compileForDebug(kShader);
  ASSERT_TRUE(p.module);
  const auto& info = p.info();
  const Variable& fragColor = *variablesNamed(info, "fragColor")[0];
  const Variable& weights = *variablesNamed(info, "weights")[0];
  bool wroteFragColor = false, wroteWeight1 = false;
  for (uint32_t k = 0; k < info.instructions.size(); ++k) {
    const auto& in = info.instructions[k];
    EXPECT_EQ(in.function < p.module->functions.size(), true);
    if (in.write.kind != MemoryAccess::Kind::Static) continue;
    uint32_t word = 0;
    const Variable* target = info.variableAt(in.write.reg, &word);
    if (target == &fragColor) {
      wroteFragColor = true;
      EXPECT_EQ(in.write.words, 4u);
      EXPECT_GE(in.operandCount, 2u);
      // Each operand id has a register the debugger can read.
      for (uint32_t o = 0; o < in.operandCount; ++o)
        EXPECT_NE(p.module->regOf[info.operands[in.firstOperand + o]], ~0u);
    }
    if (target == &weights && word == 1) wroteWeight1 = true;
  }
  EXPECT_TRUE(wroteFragColor);
  EXPECT_TRUE(wroteWeight1);
  // `light.position` is loaded (line 25) from the local's first three words.
  bool loadsLightPosition = false;
  const Variable& light = *variablesNamed(info, "light")[0];
  for (const auto& [id, from] : info.loadedFrom)
    if (&info.variables[from.variable] == &light && from.offset == 0 && from.words == 3) loadsLightPosition = true;
  EXPECT_TRUE(loadsLightPosition);
}

// A breakpoint on a line with code binds there; on the blank line 20 or the declaration-only
// line 23 it moves to the next line with code, as gdb moves it.
TEST(DebugInfo, BreakpointsBindToTheNextLineWithCode) {
  DebugProgram p = compileForDebug(kShader, frontend::ShaderStage::Fragment, "shaders/lit.frag");
  ASSERT_TRUE(p.module);
  const auto& info = p.info();
  const int32_t file = info.findFile(*p.module, "lit.frag");
  ASSERT_GE(file, 0);
  EXPECT_EQ(info.findFile(*p.module, "other.frag"), -1);
  auto at = [&](uint32_t line) { return info.bindBreakpoint(uint32_t(file), line); };
  EXPECT_EQ(at(13).line, 13u);
  EXPECT_FALSE(at(13).instructions.empty());
  EXPECT_EQ(at(20).line, 21u);
  EXPECT_EQ(at(23).line, 24u);
  EXPECT_FALSE(at(200).bound);
  std::vector<uint32_t> lines = info.linesWithCode(uint32_t(file));
  EXPECT_TRUE(std::find(lines.begin(), lines.end(), 9u) != lines.end());
  EXPECT_TRUE(std::find(lines.begin(), lines.end(), 20u) == lines.end());
  for (uint32_t k : at(13).instructions) EXPECT_EQ(lineNumber(*p.module, p.module->instructions[k].sourceLine), 13u);
}

}  // namespace
}  // namespace pipette::test
