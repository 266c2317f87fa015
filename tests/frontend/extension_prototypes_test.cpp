// The prototypes an #extension brings under an earlier #version than glslang offers its
// functions at: only for the extensions the text enables, only from the version Mesa offers
// them at, and not at all where glslang declares them itself. (The corpus, 120/ and 130/, has
// the same verdicts checked against Mesa.)
#include <gtest/gtest.h>

#include "frontend/extension_prototypes.hpp"

namespace pipette::frontend::test {

namespace {

VersionDirective desktop(int number) {
  VersionDirective v;
  v.present = true, v.number = number;
  return v;
}

}  // namespace

TEST(ExtensionPrototypes, OnlyForAnEnabledExtension) {
  const char* text = "#version 130\n  # extension GL_ARB_shading_language_packing : require\n";
  std::string p = extensionPrototypes(desktop(130), ShaderStage::Fragment, text);
  EXPECT_NE(p.find("uint packHalf2x16(vec2);"), std::string::npos) << p;
  EXPECT_EQ(p.find("textureQueryLOD"), std::string::npos) << p;
  EXPECT_EQ(extensionPrototypes(desktop(130), ShaderStage::Fragment, "#version 130\n// no extension\n"), "");
  EXPECT_EQ(extensionPrototypes(desktop(130), ShaderStage::Fragment, "#extension GL_ARB_shading_language_packing : disable\n"), "");
}

TEST(ExtensionPrototypes, OneForEachSamplerType) {
  std::string p = extensionPrototypes(desktop(130), ShaderStage::Fragment, "#extension GL_ARB_texture_query_lod : enable\n");
  EXPECT_NE(p.find("vec2 textureQueryLOD(sampler2DShadow, vec2);\n"), std::string::npos) << p;
  EXPECT_NE(p.find("vec2 textureQueryLOD(usampler3D, vec3);\n"), std::string::npos) << p;
}

TEST(ExtensionPrototypes, OnlyBetweenMesasVersionAndGlslangs) {
  const char* mix = "#extension GL_EXT_shader_integer_mix : enable\n";
  EXPECT_EQ(extensionPrototypes(desktop(120), ShaderStage::Fragment, mix), "");  // Mesa: from 1.30
  EXPECT_NE(extensionPrototypes(desktop(140), ShaderStage::Fragment, mix).find("bool mix(bool, bool, bool);"), std::string::npos);
  EXPECT_EQ(extensionPrototypes(desktop(150), ShaderStage::Fragment, mix), "");  // glslang declares them itself
  VersionDirective es = desktop(300);
  es.es = true;
  EXPECT_EQ(extensionPrototypes(es, ShaderStage::Fragment, mix), "");
}

TEST(ExtensionPrototypes, DerivativeControlInFragmentShadersRaisesTheLoweredParse) {
  const char* text = "#version 150\n#extension GL_ARB_derivative_control : enable\n";
  EXPECT_NE(extensionPrototypes(desktop(150), ShaderStage::Fragment, text).find("vec3 dFdyCoarse(vec3);"), std::string::npos);
  EXPECT_EQ(extensionPrototypes(desktop(150), ShaderStage::Vertex, text), "");  // Mesa: fragment only
  EXPECT_EQ(loweringVersionForExtensions(desktop(150), ShaderStage::Fragment, text), 400);
  EXPECT_EQ(loweringVersionForExtensions(desktop(150), ShaderStage::Vertex, text), 0);
  EXPECT_EQ(loweringVersionForExtensions(desktop(150), ShaderStage::Fragment, "#version 150\n"), 0);
}

TEST(ExtensionPrototypes, MesaIntegerFunctionsHideTheirExtensionLineFromGlslang) {
  const char* text = "#version 130\n#extension GL_MESA_shader_integer_functions : enable\nvoid main() {}\n";
  std::vector<SourceInsertion> hidden = hideUnknownExtensionLines(desktop(130), ShaderStage::Vertex, text);
  ASSERT_EQ(hidden.size(), 1u);
  EXPECT_EQ(hidden[0].offset, 13u);
  EXPECT_EQ(hidden[0].text, "//");
  std::string p = extensionPrototypes(desktop(130), ShaderStage::Vertex, text);
  EXPECT_NE(p.find("ivec3 findMSB(uvec3);"), std::string::npos) << p;
  EXPECT_NE(p.find("vec2 frexp(vec2, out ivec2);"), std::string::npos) << p;
  EXPECT_NE(p.find("void umulExtended(uvec4, uvec4, out uvec4, out uvec4);"), std::string::npos) << p;
  // GLSL 1.20 has no uint: only the int and float forms.
  std::string old = extensionPrototypes(desktop(120), ShaderStage::Vertex, text);
  EXPECT_NE(old.find("int findMSB(int);"), std::string::npos) << old;
  EXPECT_EQ(old.find("uint"), std::string::npos) << old;
  EXPECT_EQ(loweringVersionForExtensions(desktop(120), ShaderStage::Vertex, text), 400);
  EXPECT_TRUE(hideUnknownExtensionLines(desktop(130), ShaderStage::Vertex, "#version 130\n").empty());
}

}  // namespace pipette::frontend::test
