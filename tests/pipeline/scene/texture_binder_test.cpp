// The texture binder's reading of sampler declarations: the image kind a sampler type wants,
// and which element of a sampler array a --texture name picks.
#include <gtest/gtest.h>

#include "pipeline/scene/texture_binder.hpp"

namespace pipette::pipeline {
namespace {

TEST(TextureBinder, SamplerKindFollowsTheDeclaration) {
  frontend::SamplerBinding s;
  s.dimension = frontend::SamplerDim::Cube;
  s.shadow = true;
  s.resultKind = frontend::ScalarKind::Float;
  SamplerKind k = samplerKindOf(s);
  EXPECT_EQ(k.dim, interp::ImageDim::Cube);
  EXPECT_TRUE(k.shadow);
}

TEST(TextureBinder, SpecNamesOneElementOfASamplerArray) {
  frontend::SamplerBinding s;
  s.displayName = "uTex";
  s.arraySize = 3;
  uint32_t element = 0;
  EXPECT_TRUE(specNamesSampler("uTex[2]", s, &element));
  EXPECT_EQ(element, 2u);
  EXPECT_FALSE(specNamesSampler("uTex[3]", s, &element));
}

}  // namespace
}  // namespace pipette::pipeline
