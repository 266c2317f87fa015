// Test support: SPIR-V assembly -> decoded module -> lane-by-lane run.
#include "tests/interpreter/helpers/spirv_fixture.hpp"

#include <gtest/gtest.h>
#include <spirv-tools/libspirv.hpp>

namespace pipette::test {

std::shared_ptr<const interp::Module> assembleModule(const std::string& text, std::string* error) {
  spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_3);
  std::string messages;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& p,
                               const char* m) {
    messages += "line " + std::to_string(p.line) + ": " + m + "\n";
  });
  std::vector<uint32_t> words;
  if (!tools.Assemble(text, &words, SPV_TEXT_TO_BINARY_OPTION_PRESERVE_NUMERIC_IDS)) {
    *error = "assembly failed: " + messages;
    return nullptr;
  }
  if (!tools.Validate(words)) {
    *error = "validation failed: " + messages;
    return nullptr;
  }
  interp::DecodeResult r = interp::decodeModule(words);
  if (r.error) {
    *error = r.error->message;
    return nullptr;
  }
  return r.module;
}

std::string fragmentModule(const std::string& declarations, const std::string& rawBody) {
  // SPIR-V wants a function's OpVariables first in its entry block: hoist them.
  std::string variables, body;
  size_t at = 0;
  while (at < rawBody.size()) {
    size_t end = rawBody.find('\n', at);
    if (end == std::string::npos) end = rawBody.size();
    std::string line = rawBody.substr(at, end - at) + "\n";
    (line.find("OpVariable") != std::string::npos ? variables : body) += line;
    at = end + 1;
  }
  return R"(
               OpCapability Shader
               OpCapability DerivativeControl
        %std = OpExtInstImport "GLSL.std.450"
               OpMemoryModel Logical GLSL450
               OpEntryPoint Fragment %main "main" %in0 %in1 %out0
               OpExecutionMode %main OriginUpperLeft
               OpName %in0 "in0"
               OpName %in1 "in1"
               OpName %out0 "out0"
               OpDecorate %in0 Location 0
               OpDecorate %in1 Location 1
               OpDecorate %out0 Location 0
       %void = OpTypeVoid
        %fnv = OpTypeFunction %void
       %bool = OpTypeBool
        %f32 = OpTypeFloat 32
        %i32 = OpTypeInt 32 1
        %u32 = OpTypeInt 32 0
        %v2f = OpTypeVector %f32 2
        %v3f = OpTypeVector %f32 3
        %v4f = OpTypeVector %f32 4
        %v4i = OpTypeVector %i32 4
        %v4u = OpTypeVector %u32 4
        %v4b = OpTypeVector %bool 4
        %v2b = OpTypeVector %bool 2
         %m4 = OpTypeMatrix %v4f 4
         %m3 = OpTypeMatrix %v3f 3
        %m23 = OpTypeMatrix %v3f 2
     %pin4f = OpTypePointer Input %v4f
    %pout4f = OpTypePointer Output %v4f
      %pfnf = OpTypePointer Function %f32
     %pfn4f = OpTypePointer Function %v4f
     %pfni = OpTypePointer Function %i32
        %in0 = OpVariable %pin4f Input
        %in1 = OpVariable %pin4f Input
       %out0 = OpVariable %pout4f Output
       %f0 = OpConstant %f32 0
       %f1 = OpConstant %f32 1
       %f2 = OpConstant %f32 2
       %i0 = OpConstant %i32 0
       %i1 = OpConstant %i32 1
       %i2 = OpConstant %i32 2
       %i3 = OpConstant %i32 3
       %u0 = OpConstant %u32 0
       %u1 = OpConstant %u32 1
       %u2 = OpConstant %u32 2
       %u3 = OpConstant %u32 3
)" + declarations + R"(
       %main = OpFunction %void None %fnv
      %entry = OpLabel
)" + variables + R"(
          %a = OpLoad %v4f %in0
          %b = OpLoad %v4f %in1
)" + body + R"(
               OpFunctionEnd
)";
}

std::shared_ptr<const interp::Module> buildFragment(const std::string& declarations, const std::string& body) {
  std::string error;
  auto m = assembleModule(fragmentModule(declarations, body), &error);
  EXPECT_TRUE(m) << error;
  return m;
}

LaneRun runLanes(const std::shared_ptr<const interp::Module>& module, const std::vector<Vec4>& a,
                 const std::vector<Vec4>& b, interp::LaneMask lanes) {
  using interp::kLanes;
  interp::Batch batch(module);
  const interp::InterfaceVariable* in0 = module->findInput("in0");
  const interp::InterfaceVariable* in1 = module->findInput("in1");
  const interp::InterfaceVariable* out0 = module->findOutput("out0");
  for (uint32_t l = 0; l < kLanes; ++l)
    for (uint32_t c = 0; c < 4; ++c) {
      if (in0 && !a.empty()) setFloatAt(batch, in0->memoryOffset, c * kLanes + l, a[std::min<size_t>(l, a.size() - 1)][c]);
      if (in1 && !b.empty()) setFloatAt(batch, in1->memoryOffset, c * kLanes + l, b[std::min<size_t>(l, b.size() - 1)][c]);
    }
  LaneRun run;
  run.result = batch.run(lanes);
  run.discarded = batch.discardedLanes();
  for (uint32_t l = 0; l < kLanes; ++l) {
    Vec4 v{};
    for (uint32_t c = 0; c < 4; ++c) v[c] = out0 ? floatAt(batch, out0->memoryOffset, c * kLanes + l) : 0.0f;
    run.out.push_back(v);
  }
  return run;
}

}  // namespace pipette::test
