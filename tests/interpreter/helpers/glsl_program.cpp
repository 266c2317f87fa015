// Test support: GLSL -> SPIR-V (frontend) -> Module (interpreter).
#include "tests/interpreter/helpers/glsl_program.hpp"

#include <gtest/gtest.h>

namespace pipette::test {

GlslProgram compileGlsl(const std::string& source, frontend::ShaderStage stage, bool optimize,
                        const std::string& path) {
  GlslProgram p;
  frontend::CompileOptions options;
  options.optimize = optimize;
  const std::string name = path.empty() ? (stage == frontend::ShaderStage::Vertex ? "t.vert" : "t.frag") : path;
  p.compiled = frontend::compileShader({name, source, stage}, options);
  EXPECT_TRUE(p.compiled.ok) << frontend::formatDiagnostics(p.compiled.diagnostics);
  if (!p.compiled.ok) return p;
  interp::DecodeResult r = interp::decodeModule(p.compiled.spirv);
  EXPECT_FALSE(r.error) << (r.error ? r.error->message : "");
  p.module = r.module;
  return p;
}

void bindUniforms(interp::StageRunner& runner, const frontend::UniformData& data) {
  runner.bindBuffer(data.set(), data.binding(), std::as_bytes(std::span<const uint8_t>(data.bytes())));
}

const char* const kControlFlowShader = R"(#version 330 core
in float vX;
out vec4 fragColor;
void classify(in int n, out int kind, inout float acc) {
  kind = 0;
  if (n < 0) { kind = -1; return; }
  for (int i = 0; i < 100; ++i) {
    if (i >= n) break;
    if (i % 3 == 1) continue;
    acc += float(i);
  }
  switch (n % 4) {
    case 0: kind = 10;
    case 1: kind += 1; break;
    case 2: kind = 20; break;
    default: kind = 30;
  }
}
void main() {
  int n = int(vX);
  if (n == 13) discard;
  int kind;
  float acc = 0.5;
  classify(n, kind, acc);
  fragColor = vec4(float(kind), acc, float(n), 1.0);
}
)";

const char* const kEarlyReturnShader = R"(#version 330 core
in float vX;
out vec4 fragColor;
void main() {
  if (vX < 5.0) {
    fragColor = vec4(1.0, 2.0, 3.0, 4.0);
    return;
  }
  fragColor = vec4(vX, vX, 0.0, 1.0);
}
)";

}  // namespace pipette::test
