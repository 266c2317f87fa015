// Vertex stage: a hand-written SPIR-V vertex shader run over 20 vertices (one full batch and
// one partial), checking the record layout, gl_Position, a varying, gl_VertexIndex and the
// (0, 0, 0, 1) default of missing attribute components.
#include "pipeline/vertex_stage.hpp"

#include <gtest/gtest.h>
#include <spirv-tools/libspirv.h>

namespace pipette::pipeline {
namespace {

std::shared_ptr<const interp::Module> assemble(const std::string& text) {
  spv_context ctx = spvContextCreate(SPV_ENV_UNIVERSAL_1_3);
  spv_binary binary = nullptr;
  spv_diagnostic diag = nullptr;
  spv_result_t r = spvTextToBinary(ctx, text.c_str(), text.size(), &binary, &diag);
  std::string message = diag ? diag->error : "";
  EXPECT_EQ(r, SPV_SUCCESS) << message;
  std::shared_ptr<const interp::Module> module;
  if (r == SPV_SUCCESS) {
    interp::DecodeResult d = interp::decodeModule({binary->code, binary->wordCount});
    EXPECT_FALSE(d.error) << (d.error ? d.error->message : "");
    module = d.module;
  }
  spvBinaryDestroy(binary);
  spvDiagnosticDestroy(diag);
  spvContextDestroy(ctx);
  return module;
}

// gl_Position = pos * 2; vColor = vec4(color.xyz, float(gl_VertexIndex)); color is read as a
// vec4 but supplied with 2 components, so color.z = 0 (and w would be 1).
const char* kShader = R"(
               OpCapability Shader
               OpMemoryModel Logical GLSL450
               OpEntryPoint Vertex %main "main" %pos %color %glpos %vcolor %vid
               OpDecorate %pos Location 0
               OpDecorate %color Location 1
               OpDecorate %glpos BuiltIn Position
               OpDecorate %vcolor Location 0
               OpDecorate %vid BuiltIn VertexIndex
       %void = OpTypeVoid
         %fn = OpTypeFunction %void
        %f32 = OpTypeFloat 32
        %i32 = OpTypeInt 32 1
         %v4 = OpTypeVector %f32 4
        %pin = OpTypePointer Input %v4
       %pout = OpTypePointer Output %v4
       %pini = OpTypePointer Input %i32
        %pos = OpVariable %pin Input
      %color = OpVariable %pin Input
        %vid = OpVariable %pini Input
      %glpos = OpVariable %pout Output
     %vcolor = OpVariable %pout Output
        %two = OpConstant %f32 2
       %main = OpFunction %void None %fn
      %entry = OpLabel
          %p = OpLoad %v4 %pos
         %p2 = OpVectorTimesScalar %v4 %p %two
               OpStore %glpos %p2
          %c = OpLoad %v4 %color
         %id = OpLoad %i32 %vid
        %idf = OpConvertSToF %f32 %id
         %c2 = OpCompositeInsert %v4 %idf %c 3
               OpStore %vcolor %c2
               OpReturn
               OpFunctionEnd
)";

TEST(VertexStage, ShadesBatchesIntoClipRecords) {
  auto module = assemble(kShader);
  ASSERT_TRUE(module);
  VertexStage stage(module);
  const VertexOutputLayout& layout = stage.layout();
  EXPECT_EQ(layout.clip.clipDistanceCount, 0u);
  EXPECT_EQ(layout.pointSizeOffset, -1);
  ASSERT_EQ(layout.varyings.size(), 1u);
  EXPECT_EQ(layout.varyings[0].location, 0);
  EXPECT_EQ(layout.varyings[0].offset, 4u);
  EXPECT_EQ(layout.clip.stride(), 8u);

  const uint32_t n = 20;
  std::vector<float> pos, color;
  for (uint32_t i = 0; i < n; ++i) {
    pos.insert(pos.end(), {float(i), -float(i), 0.5f, 1.0f});
    color.insert(color.end(), {0.25f * i, 1.0f});
  }
  std::vector<VertexAttribute> attributes{VertexAttribute::fromFloats(0, 4, pos), VertexAttribute::fromFloats(1, 2, color)};
  std::vector<float> records;
  interp::RunResult r = stage.run(attributes, n, records);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(records.size(), n * 8u);
  for (uint32_t i = 0; i < n; ++i) {
    const float* v = &records[i * 8];
    EXPECT_EQ(v[0], 2.0f * i) << i;
    EXPECT_EQ(v[1], -2.0f * i);
    EXPECT_EQ(v[2], 1.0f);
    EXPECT_EQ(v[3], 2.0f);
    EXPECT_EQ(v[4], 0.25f * i);
    EXPECT_EQ(v[5], 1.0f);
    EXPECT_EQ(v[6], 0.0f);       // missing component z defaults to 0
    EXPECT_EQ(v[7], float(i));   // gl_VertexIndex
  }
}

}  // namespace
}  // namespace pipette::pipeline
