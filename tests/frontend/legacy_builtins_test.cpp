// The legacy-name contract: table lookups, display names, and the preamble the lowering plan
// builds (only what the shader uses; none of it for a plain 330 core shader).
#include <gtest/gtest.h>

#include "frontend/legacy_builtins.hpp"
#include "frontend/shader_lowering.hpp"
#include "frontend/source_text.hpp"

namespace pipette::frontend {

TEST(LegacyBuiltins, ContractNames) {
  for (const LegacyBuiltin& b : legacyBuiltins()) {
    EXPECT_TRUE(b.glName.starts_with("gl_") || b.vertexRole == LegacyRole::Function) << b.glName;
    if (b.vertexRole == LegacyRole::Function || b.vertexRole == LegacyRole::Constant) continue;
    EXPECT_EQ("pipette_" + std::string(b.glName.substr(3)), b.loweredName) << b.glName;
  }
  const LegacyBuiltin* vertex = findLegacyBuiltin("gl_Vertex");
  ASSERT_NE(vertex, nullptr);
  EXPECT_EQ(vertex->loweredName, "pipette_Vertex");
  EXPECT_EQ(legacyRole(*vertex, ShaderStage::Vertex), LegacyRole::Input);
  EXPECT_EQ(legacyRole(*vertex, ShaderStage::Fragment), LegacyRole::None);
  EXPECT_EQ(legacyRole(*findLegacyBuiltin("gl_Color"), ShaderStage::Fragment), LegacyRole::Input);
  EXPECT_EQ(legacyRole(*findLegacyBuiltin("gl_TexCoord"), ShaderStage::Vertex), LegacyRole::Output);
  EXPECT_EQ(legacyRole(*findLegacyBuiltin("gl_ModelViewProjectionMatrix"), ShaderStage::Vertex), LegacyRole::Uniform);
  EXPECT_EQ(findLegacyBuiltin("gl_FragColor")->location, 0);
  EXPECT_EQ(findLegacyBuiltin("gl_FragData")->arraySize, 8);
  EXPECT_EQ(findLegacyByLoweredName("pipette_MultiTexCoord3")->glName, "gl_MultiTexCoord3");
  EXPECT_EQ(findLegacyBuiltin("gl_Position"), nullptr);  // real built-ins are not lowered
  EXPECT_EQ(findLegacyByLoweredName("vColor"), nullptr);
}

TEST(LegacyBuiltins, DisplayNames) {
  EXPECT_EQ(legacyDisplayName("pipette_LightSource[1].position"), "gl_LightSource[1].position");
  EXPECT_EQ(legacyDisplayName("pipette_TexCoord"), "gl_TexCoord");
  EXPECT_EQ(legacyDisplayName("uColor"), "uColor");
  EXPECT_EQ(legacyDisplayName("pipette_Unknown"), "pipette_Unknown");
}

TEST(ShaderLowering, Core330NeedsNothing) {
  SourceText text("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  LoweringPlan plan = planLowering(findVersionDirective(text), ShaderStage::Fragment, text.text());
  EXPECT_FALSE(plan.forceVersion);
  EXPECT_TRUE(plan.preamble.empty());
  EXPECT_TRUE(plan.legacyNames.empty());
}

TEST(ShaderLowering, LegacyShaderGetsOnlyWhatItUses) {
  SourceText text("#version 120\n// gl_Normal in a comment is not a use\nvoid main() { gl_Position = ftransform(); }\n");
  LoweringPlan plan = planLowering(findVersionDirective(text), ShaderStage::Vertex, text.text());
  EXPECT_TRUE(plan.forceVersion);
  EXPECT_EQ(plan.version, 330);
  EXPECT_FALSE(plan.es);
  EXPECT_EQ(plan.commentOutLine, 1);
  EXPECT_NE(plan.preamble.find("#define gl_Vertex pipette_Vertex\nin highp vec4 pipette_Vertex;"), std::string::npos)
      << plan.preamble;
  EXPECT_NE(plan.preamble.find("uniform highp mat4 pipette_ModelViewProjectionMatrix;"), std::string::npos);
  EXPECT_NE(plan.preamble.find("#define ftransform() (pipette_ModelViewProjectionMatrix * pipette_Vertex)"),
            std::string::npos);
  EXPECT_EQ(plan.preamble.find("Normal"), std::string::npos);
  EXPECT_EQ(plan.legacyNames, std::vector<std::string>{"ftransform"});
  std::string forGlslang = textForGlslang(plan, text.text());
  EXPECT_TRUE(forGlslang.starts_with("//#version 120\n")) << forGlslang;
}

TEST(ShaderLowering, EsVersionsAreForcedTo310) {
  SourceText text("#version 100\nprecision mediump float;\nvarying vec2 v;\nvoid main() { gl_FragColor = vec4(v, 0.0, 1.0); }\n");
  LoweringPlan plan = planLowering(findVersionDirective(text), ShaderStage::Fragment, text.text());
  EXPECT_TRUE(plan.forceVersion);
  EXPECT_EQ(plan.version, 310);
  EXPECT_TRUE(plan.es);
  EXPECT_NE(plan.preamble.find("#define varying in\n"), std::string::npos);
  EXPECT_NE(plan.preamble.find("layout(location = 0) out highp vec4 pipette_FragColor;"), std::string::npos);
}

}  // namespace pipette::frontend
