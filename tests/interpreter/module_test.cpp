// Decoding: interface reflection, and refusal (with the opcode or capability named) of
// what the interpreter does not implement, never a silent zero.
#include <gtest/gtest.h>

#include "tests/interpreter/helpers/spirv_fixture.hpp"

namespace pipette::test {
namespace {

TEST(Module, ListsInterfaceVariablesWithLocations) {
  std::string error;
  auto m = assembleModule(fragmentModule("", "OpStore %out0 %a\nOpReturn"), &error);
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(m->stage, interp::Stage::Fragment);
  ASSERT_EQ(m->inputs.size(), 2u);
  EXPECT_EQ(m->inputs[0].name, "in0");
  EXPECT_EQ(m->inputs[1].location, 1);
  ASSERT_EQ(m->outputs.size(), 1u);
  EXPECT_EQ(m->outputs[0].words, 4u);
}

TEST(Module, RefusesUnsupportedCapabilityByName) {
  std::string text = fragmentModule("", "OpStore %out0 %a\nOpReturn");
  text.insert(text.find("OpCapability Shader"), "OpCapability Float64\n");
  text.insert(text.find("%void = OpTypeVoid"), "%f64 = OpTypeFloat 64\n");
  std::string error;
  auto m = assembleModule(text, &error);
  EXPECT_FALSE(m);
  EXPECT_NE(error.find("Float64"), std::string::npos) << error;
}

TEST(Module, RefusesUnimplementedInstructionWithSourceLine) {
  // Storage images (imageLoad) are valid SPIR-V for a fragment shader, and not implemented.
  std::string text = fragmentModule(R"(
      %img = OpTypeImage %f32 2D 0 0 0 2 Rgba32f
      %pimg = OpTypePointer UniformConstant %img
      %tex = OpVariable %pimg UniformConstant
      %v2i = OpTypeVector %i32 2
      %c00 = OpConstantComposite %v2i %i0 %i0)", R"(
      OpLine %file 12 5
      %s = OpLoad %img %tex
      %texel = OpImageRead %v4f %s %c00
      OpStore %out0 %texel
      OpReturn)");
  text.insert(text.find("OpName %in0"), "%file = OpString \"student.frag\"\n");
  text.insert(text.find("%void = OpTypeVoid"), "OpDecorate %tex Binding 0\nOpDecorate %tex DescriptorSet 0\n");
  std::string error;
  auto m = assembleModule(text, &error);
  EXPECT_FALSE(m);
  EXPECT_NE(error.find("OpImageRead"), std::string::npos) << error;
  EXPECT_NE(error.find("student.frag:12:5"), std::string::npos) << error;
}

TEST(Module, RejectsGarbageWords) {
  std::vector<uint32_t> words = {0x07230203, 0x00010000, 0, 100, 0, 0xffff0001};
  interp::DecodeResult r = interp::decodeModule(words);
  ASSERT_TRUE(r.error.has_value());
  EXPECT_NE(r.error->message.find("malformed"), std::string::npos) << r.error->message;
  std::vector<uint32_t> notSpirv = {1, 2, 3};
  EXPECT_TRUE(interp::decodeModule(notSpirv).error.has_value());
}

}  // namespace
}  // namespace pipette::test
