// --optimize: spirv-opt's performance passes keep OpLine and the result still validates;
// shaders that would explode when inlined run unoptimized (with a note), never hang.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "frontend/spirv_disassembly.hpp"
#include "frontend/spirv_passes.hpp"
#include "frontend/spirv_validator.hpp"
#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend::test {

namespace {

int countOf(const std::string& text, const std::string& needle) {
  int n = 0;
  for (size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(SpirvPasses, OptimizedExamplesValidateAndKeepLines) {
  for (const char* path : {"shaders/examples/phong.frag", "shaders/examples/gouraud.vert", "shaders/examples/flat.frag",
                           "shaders/examples/legacy/lambert.vert", "shaders/examples/es/textured.frag"}) {
    CompileOptions options;
    options.optimize = true;
    CompiledShader optimized = compileFile(path, options);
    CompiledShader plain = compileFile(path);
    ASSERT_TRUE(optimized.ok) << path << "\n" << allDiagnostics(optimized);
    EXPECT_FALSE(validateSpirvForOpenGl(optimized.spirv, path).has_value());
    EXPECT_LE(optimized.spirv.size(), plain.spirv.size()) << path;
    EXPECT_GT(countOf(disassembleSpirv(optimized.spirv), "OpLine"), 0) << path;
    // The interface the code uses survives optimization (unused built-in inputs may go).
    for (const StageVariable& in : plain.reflection.inputs)
      if (in.used) {
        EXPECT_NE(optimized.reflection.findInput(in.name), nullptr) << path << " " << in.name;
      }
    EXPECT_EQ(optimized.reflection.uniforms.size(), plain.reflection.uniforms.size()) << path;
  }
}

TEST(SpirvPasses, OptimizationInlinesCalls) {
  CompileOptions options;
  options.optimize = true;
  const char* text = "#version 330 core\nout vec4 c;\nuniform float k;\nfloat sq(float x) { return x * x; }\n"
                     "void main() { c = vec4(sq(k) + sq(2.0 * k)); }\n";
  CompiledShader plain = compileFs(text);
  CompiledShader optimized = compile(text, ShaderStage::Fragment, "", options);
  ASSERT_TRUE(optimized.ok) << allDiagnostics(optimized);
  EXPECT_EQ(countOf(disassembleSpirv(plain.spirv), "OpFunctionCall"), 2);
  EXPECT_EQ(countOf(disassembleSpirv(optimized.spirv), "OpFunctionCall"), 0);
}

TEST(SpirvPasses, InlineExplosionIsLeftUnoptimized) {
  // Like piglit's glsl-fs-inline-explosion: f0 calls f1 twice, ... 2^40 calls when inlined.
  std::string text = "#version 330 core\nout vec4 c;\nvoid f40() { c = exp(c); }\n";
  for (int i = 39; i >= 0; --i)
    text += "void f" + std::to_string(i) + "() { f" + std::to_string(i + 1) + "(); f" + std::to_string(i + 1) + "(); }\n";
  text += "void main() { c = vec4(0.1); f0(); }\n";
  CompileOptions options;
  options.optimize = true;
  auto start = std::chrono::steady_clock::now();
  CompiledShader s = compile(text, ShaderStage::Fragment, "", options);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(s.ok) << allDiagnostics(s);
  EXPECT_LT(seconds, 5.0);
  ASSERT_EQ(s.diagnostics.size(), 1u);
  EXPECT_EQ(s.diagnostics[0].severity, Severity::Note);
  EXPECT_NE(s.diagnostics[0].message.find("not optimizing"), std::string::npos);
  EXPECT_GT(estimateInlinedSize(s.spirv), kMaxInlinedInstructions);
}

TEST(SpirvPasses, InlinedSizeEstimate) {
  CompiledShader s = compileFs("#version 330 core\nout vec4 c;\nvoid g() { c += vec4(1.0); }\n"
                               "void f() { g(); g(); g(); }\nvoid main() { c = vec4(0.0); f(); f(); }\n");
  ASSERT_TRUE(s.ok);
  uint64_t size = estimateInlinedSize(s.spirv);
  EXPECT_GT(size, 6u * 5u);  // six copies of g's body at least
  EXPECT_LT(size, 400u);
}

TEST(SpirvPasses, CompilingFromManyThreadsAtOnce) {
  std::vector<std::thread> threads;
  std::vector<int> ok(8, 0);
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([t, &ok] {
      const char* path = t % 2 ? "shaders/examples/phong.frag" : "shaders/examples/legacy/lambert.vert";
      CompileOptions options;
      options.optimize = t % 4 < 2;
      ok[t] = compileFile(path, options).ok ? 1 : 0;
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(ok, std::vector<int>(8, 1));
}

TEST(SpirvPasses, ValidatorReportsInternalErrorNotCrash) {
  CompiledShader s = compileFile("shaders/examples/lambert.frag");
  ASSERT_TRUE(s.ok);
  std::vector<uint32_t> broken = s.spirv;
  broken.resize(broken.size() / 2);
  std::optional<Diagnostic> d = validateSpirv(broken, "lambert.frag");
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->severity, Severity::Error);
  EXPECT_NE(d->message.find("internal error"), std::string::npos);
}

namespace {

// The line operands of every OpLine (opcode 8: file, line, column).
std::vector<uint32_t> opLines(const std::vector<uint32_t>& words) {
  std::vector<uint32_t> lines;
  for (size_t i = 5; i < words.size();) {
    uint32_t op = words[i] & 0xffff, count = words[i] >> 16;
    if (count == 0) break;
    if (op == 8 && count >= 4) lines.push_back(words[i + 2]);
    i += count;
  }
  return lines;
}

}  // namespace

TEST(SpirvPasses, OpLinesAreTheStudentsLinesDespiteThePreamble) {
  CompiledShader vs = compileVs("#version 110\nvarying vec4 c;\nvoid main() {\n  c = gl_Color;\n"
                                "  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n}\n", "legacy.vert");
  ASSERT_TRUE(vs.ok) << allDiagnostics(vs);
  std::vector<uint32_t> lines = opLines(vs.spirv);
  EXPECT_NE(std::find(lines.begin(), lines.end(), 4u), lines.end());
  EXPECT_NE(std::find(lines.begin(), lines.end(), 5u), lines.end());
  for (uint32_t line : lines) EXPECT_LE(line, 6u);
  EXPECT_EQ(vs.reflection.sourceFile, "legacy.vert");
  std::string text = disassembleSpirv(vs.spirv);
  EXPECT_NE(text.find("OpString \"legacy.vert\""), std::string::npos);
  CompileOptions noDebug;
  noDebug.debugInfo = false;
  CompiledShader bare = compile(vs.sourceText, ShaderStage::Vertex, "legacy.vert", noDebug);
  ASSERT_TRUE(bare.ok) << allDiagnostics(bare);
  EXPECT_TRUE(opLines(bare.spirv).empty());
}

}  // namespace pipette::frontend::test
