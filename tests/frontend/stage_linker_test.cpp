// The vertex/fragment link check: unwritten fragment inputs, type and interpolation
// mismatches (errors naming both files and both lines), location matching, legacy colours,
// uniforms declared with two types.
#include <gtest/gtest.h>

#include "frontend/stage_linker.hpp"
#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend::test {

namespace {

const char* kVs = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
out vec3 vNormal;
flat out int vId;
out vec2 vUv;
void main() {
  vNormal = aPosition;
  vId = gl_VertexID;
  vUv = aPosition.xy;
  gl_Position = vec4(aPosition, 1.0);
}
)";

LinkResult link(const std::string& vs, const std::string& fs) {
  CompiledShader v = compileVs(vs, "vs.vert");
  CompiledShader f = compileFs(fs, "fs.frag");
  EXPECT_TRUE(v.ok) << allDiagnostics(v);
  EXPECT_TRUE(f.ok) << allDiagnostics(f);
  return linkStages(v, f);
}

const VaryingLink* linkFor(const LinkResult& r, const std::string& fragmentInput) {
  for (const VaryingLink& v : r.varyings)
    if (v.fragmentInput == fragmentInput) return &v;
  return nullptr;
}

}  // namespace

// SPIR-V has no decoration for `smooth`; the link records whether a qualifier was written, so
// that a redeclared `smooth out vec4 gl_FrontColor` wins over glShadeModel(GL_FLAT). (The
// fragment shader's gl_Color must then say smooth too; see the qualifier-match test below.)
TEST(StageLinker, RecordsWrittenInterpolationQualifiers) {
  LinkResult r = link(R"(#version 130
smooth out vec4 gl_FrontColor;
out vec4 vPlain;
void main() { gl_FrontColor = gl_Color; vPlain = gl_Color; gl_Position = gl_Vertex; }
)", R"(#version 130
smooth in vec4 gl_Color;
in vec4 vPlain;
void main() { gl_FragColor = gl_Color + vPlain; }
)");
  ASSERT_TRUE(r.ok) << formatDiagnostics(r.diagnostics);
  const VaryingLink* color = linkFor(r, "pipette_Color");
  const VaryingLink* plain = linkFor(r, "vPlain");
  ASSERT_TRUE(color && plain);
  EXPECT_TRUE(color->explicitInterpolation);
  EXPECT_FALSE(plain->explicitInterpolation);
}

TEST(StageLinker, MatchingNamesLink) {
  LinkResult r = link(kVs, "#version 330 core\nin vec3 vNormal;\nflat in int vId;\nin vec2 vUv;\nout vec4 c;\n"
                           "void main() { c = vec4(vNormal, float(vId)) + vec4(vUv, 0.0, 0.0) + gl_FragCoord; }\n");
  EXPECT_TRUE(r.ok) << formatDiagnostics(r.diagnostics);
  EXPECT_TRUE(r.diagnostics.empty());
  ASSERT_EQ(r.varyings.size(), 3u);  // gl_FragCoord is not linked
  const VaryingLink* id = linkFor(r, "vId");
  ASSERT_NE(id, nullptr);
  EXPECT_EQ(id->vertexOutput, "vId");
  EXPECT_GE(id->vertexLocation, 0);
  EXPECT_GE(id->fragmentLocation, 0);
}

TEST(StageLinker, UnwrittenInputNamesBothFilesAndLines) {
  LinkResult r = link(kVs, "#version 330 core\nin vec3 vNormal;\nout vec4 c;\n\n"
                           "in vec3    vColor;\nvoid main() { c = vec4(vNormal + vColor, 1.0); }\n");
  EXPECT_FALSE(r.ok);
  ASSERT_GE(r.diagnostics.size(), 2u);
  EXPECT_EQ(formatDiagnostic(r.diagnostics[0]),
            "fs.frag:5:12: error: 'vColor' is not written by the vertex shader\n"
            "in vec3    vColor;\n"
            "           ^\n");
  EXPECT_EQ(r.diagnostics[1].severity, Severity::Note);
  EXPECT_EQ(r.diagnostics[1].file, "vs.vert");
  EXPECT_EQ(r.diagnostics[1].line, 6);  // the vertex shader's main()
  EXPECT_NE(r.diagnostics[1].message.find("declares no output 'vColor'"), std::string::npos);
}

TEST(StageLinker, MisspeltOutputIsSuggested) {
  LinkResult r = link(kVs, "#version 330 core\nin vec2 vUV;\nout vec4 c;\nvoid main() { c = vec4(vUV, 0.0, 1.0); }\n");
  EXPECT_FALSE(r.ok);
  ASSERT_GE(r.diagnostics.size(), 2u);
  EXPECT_EQ(r.diagnostics[1].file, "vs.vert");
  EXPECT_EQ(r.diagnostics[1].line, 5);
  EXPECT_NE(r.diagnostics[1].message.find("did you mean 'vUv'"), std::string::npos) << r.diagnostics[1].message;
}

TEST(StageLinker, UnusedUnwrittenInputIsNoError) {
  LinkResult r = link(kVs, "#version 330 core\nin vec3 vSpare;\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  EXPECT_TRUE(r.ok) << formatDiagnostics(r.diagnostics);
}

TEST(StageLinker, TypeMismatchNamesBothShaders) {
  LinkResult r = link(kVs, "#version 330 core\nin vec4 vNormal;\nout vec4 c;\nvoid main() { c = vNormal; }\n");
  EXPECT_FALSE(r.ok);
  ASSERT_GE(r.diagnostics.size(), 2u);
  const Diagnostic& e = r.diagnostics[0];
  EXPECT_EQ(e.file, "fs.frag");
  EXPECT_EQ(e.line, 2);
  EXPECT_EQ(e.column, 9);
  EXPECT_NE(e.message.find("'vNormal' is vec4 here but vec3 in the vertex shader"), std::string::npos) << e.message;
  EXPECT_EQ(r.diagnostics[1].file, "vs.vert");
  EXPECT_EQ(r.diagnostics[1].line, 3);
  EXPECT_EQ(r.diagnostics[1].column, 10);
}

TEST(StageLinker, InterpolationMismatchNamesBothShaders) {
  LinkResult r = link(kVs, "#version 330 core\nin vec3 vNormal;\nflat in vec2 vUv;\nout vec4 c;\n"
                           "void main() { c = vec4(vNormal, vUv.x); }\n");
  EXPECT_FALSE(r.ok);
  ASSERT_GE(r.diagnostics.size(), 2u);
  EXPECT_EQ(r.diagnostics[0].line, 3);
  EXPECT_NE(r.diagnostics[0].message.find("'vUv' is flat here but smooth in the vertex shader"), std::string::npos)
      << r.diagnostics[0].message;
  EXPECT_EQ(r.diagnostics[1].file, "vs.vert");
  EXPECT_EQ(r.diagnostics[1].line, 5);
}

TEST(StageLinker, ExplicitLocationsMatchAcrossNames) {
  LinkResult r = link("#version 410 core\nlayout(location = 3) out vec3 vA;\nvoid main() { vA = vec3(1.0); gl_Position = vec4(0.0); }\n",
                      "#version 410 core\nlayout(location = 3) in vec3 vB;\nout vec4 c;\nvoid main() { c = vec4(vB, 1.0); }\n");
  EXPECT_TRUE(r.ok) << formatDiagnostics(r.diagnostics);
  const VaryingLink* b = linkFor(r, "vB");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->vertexOutput, "vA");
  EXPECT_EQ(b->vertexLocation, 3);
  EXPECT_EQ(b->fragmentLocation, 3);
}

TEST(StageLinker, LegacyColorsFrontAndBack) {
  LinkResult r = link("#version 110\nvoid main() { gl_FrontColor = vec4(1.0); gl_BackColor = vec4(0.5);\n"
                      "  gl_TexCoord[0] = gl_MultiTexCoord0; gl_Position = ftransform(); }\n",
                      "#version 110\nvoid main() { gl_FragColor = gl_Color * gl_TexCoord[0]; }\n");
  EXPECT_TRUE(r.ok) << formatDiagnostics(r.diagnostics);
  const VaryingLink* color = linkFor(r, "pipette_Color");
  ASSERT_NE(color, nullptr);
  EXPECT_EQ(color->vertexOutput, "pipette_FrontColor");
  EXPECT_EQ(color->backVertexOutput, "pipette_BackColor");
  EXPECT_GE(color->backVertexLocation, 0);
  const VaryingLink* tex = linkFor(r, "pipette_TexCoord");
  ASSERT_NE(tex, nullptr);
  EXPECT_EQ(tex->vertexOutput, "pipette_TexCoord");
  EXPECT_EQ(tex->locationCount, 8);
}

TEST(StageLinker, LegacyTexCoordSizesMayDiffer) {
  LinkResult r = link("#version 120\nvarying vec4 gl_TexCoord[4];\nvoid main() { gl_TexCoord[3] = vec4(1.0); gl_Position = ftransform(); }\n",
                      "#version 120\nvoid main() { gl_FragColor = gl_TexCoord[1] + gl_TexCoord[3]; }\n");
  EXPECT_TRUE(r.ok) << formatDiagnostics(r.diagnostics);
}

TEST(StageLinker, LegacyColorNobodyWritesIsAWarning) {
  LinkResult r = link("#version 110\nvoid main() { gl_Position = ftransform(); }\n",
                      "#version 110\nvoid main() { gl_FragColor = gl_Color; }\n");
  EXPECT_TRUE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].severity, Severity::Warning);
  EXPECT_NE(r.diagnostics[0].message.find("'gl_Color' is read"), std::string::npos);
  EXPECT_EQ(r.diagnostics[0].line, 2);
}

TEST(StageLinker, ExamplePairsLink) {
  for (const char* name : {"flat", "gouraud", "phong", "lambert", "legacy/lambert", "es/textured"}) {
    std::string base = std::string("shaders/examples/") + name;
    LinkResult r = linkStages(compileFile(base + ".vert"), compileFile(base + ".frag"));
    EXPECT_TRUE(r.ok) << name << "\n" << formatDiagnostics(r.diagnostics);
    EXPECT_TRUE(r.diagnostics.empty()) << name << "\n" << formatDiagnostics(r.diagnostics);
  }
}

}  // namespace pipette::frontend::test

namespace pipette::frontend::test {

// GLSL 1.30 4.3.7 as Mesa checks it: a redeclared gl_Color's qualifier must be the one of the
// gl_BackColor the vertex shader writes; "unqualified" differs from "smooth" for the colours.
TEST(StageLinker, LegacyColorQualifierMustMatchTheWrittenColor) {
  const char* vs = "#version 130\nvoid main() { gl_Position = vec4(0); gl_BackColor = vec4(0); }\n";
  LinkResult r = link(vs, "#version 130\nsmooth in vec4 gl_Color;\nout vec4 c;\nvoid main() { c = gl_Color; }\n");
  EXPECT_FALSE(r.ok);
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_NE(r.diagnostics[0].message.find("'gl_Color' is smooth here but 'gl_BackColor' is unqualified"),
            std::string::npos)
      << r.diagnostics[0].message;
  LinkResult same = link("#version 130\nflat out vec4 gl_BackColor;\n"
                         "void main() { gl_Position = vec4(0); gl_BackColor = vec4(0); }\n",
                         "#version 130\nflat in vec4 gl_Color;\nout vec4 c;\nvoid main() { c = gl_Color; }\n");
  EXPECT_TRUE(same.ok) << formatDiagnostics(same.diagnostics);
}

// Interface blocks match by block name; members are named Blk.member and take consecutive
// locations; a block with other members in the other stage does not link.
TEST(StageLinker, InterfaceBlocksMatchByBlockName) {
  const char* vs = "#version 150\nout Blk { vec4 a; mat2 m; flat int i; } vsOut;\n"
                   "void main() { vsOut.a = vec4(1); vsOut.m = mat2(1); vsOut.i = 1; gl_Position = vec4(0); }\n";
  LinkResult r = link(vs, "#version 150\nin Blk { vec4 a; mat2 m; flat int i; } fsIn;\nout vec4 c;\n"
                          "void main() { c = fsIn.a + vec4(fsIn.m[1], 0, fsIn.i); }\n");
  ASSERT_TRUE(r.ok) << formatDiagnostics(r.diagnostics);
  const VaryingLink* i = linkFor(r, "Blk.i");
  ASSERT_NE(i, nullptr);
  EXPECT_TRUE(i->blockMember);
  EXPECT_EQ(i->memberInterpolation, Interpolation::Flat);
  EXPECT_EQ(i->fragmentLocation - linkFor(r, "Blk.a")->fragmentLocation, 3);  // a, then m's two columns
  LinkResult other = link(vs, "#version 150\nin Blk { vec4 a; mat2 m; } fsIn;\nout vec4 c;\nvoid main() { c = fsIn.a; }\n");
  EXPECT_FALSE(other.ok);
}

// GLSL 4.3.5: a uniform in both stages is one uniform; Mesa refuses `uniform vec3 tint;` against
// `uniform vec4 tint;`, and neither --set form could set it.
TEST(StageLinker, UniformOfOneNameWithTwoTypesNamesBothLines) {
  LinkResult r = link("#version 330 core\nuniform vec3 tint;\nvoid main() { gl_Position = vec4(tint, 1.0); }\n",
                      "#version 330 core\nout vec4 c;\n\nuniform vec4 tint;\nvoid main() { c = tint; }\n");
  ASSERT_FALSE(r.ok);
  ASSERT_GE(r.diagnostics.size(), 2u);
  const Diagnostic& error = r.diagnostics[0];
  EXPECT_EQ(error.severity, Severity::Error);
  EXPECT_EQ(error.file, "fs.frag");
  EXPECT_EQ(error.line, 4);
  EXPECT_EQ(error.column, 14);
  EXPECT_NE(error.message.find("uniform 'tint' is vec4 here but vec3 in the vertex shader"), std::string::npos) << error.message;
  const Diagnostic& note = r.diagnostics[1];
  EXPECT_EQ(note.severity, Severity::Note);
  EXPECT_EQ(note.file, "vs.vert");
  EXPECT_EQ(note.line, 2);
  EXPECT_EQ(note.column, 14);
}

TEST(StageLinker, UniformStructsAndSamplersMustMatchToo) {
  const char* vs = "#version 330 core\nstruct Light { vec3 position; vec3 color; };\nuniform Light light;\n"
                   "uniform sampler2D tex;\nvoid main() { gl_Position = vec4(light.position + texture(tex, vec2(0)).xyz, 1.0); }\n";
  LinkResult other = link(vs, "#version 330 core\nstruct Light { vec3 position; float intensity; };\nuniform Light light;\n"
                              "uniform sampler2D tex;\nout vec4 c;\nvoid main() { c = vec4(light.position * light.intensity, 1.0); }\n");
  ASSERT_FALSE(other.ok);
  EXPECT_NE(other.diagnostics[0].message.find("uniform 'light' has other members here"), std::string::npos)
      << formatDiagnostics(other.diagnostics);
  LinkResult sampler = link(vs, "#version 330 core\nstruct Light { vec3 position; vec3 color; };\nuniform Light light;\n"
                                "uniform samplerCube tex;\nout vec4 c;\nvoid main() { c = texture(tex, light.color); }\n");
  ASSERT_FALSE(sampler.ok);
  EXPECT_NE(sampler.diagnostics[0].message.find("'tex' is samplerCube here but sampler2D"), std::string::npos)
      << formatDiagnostics(sampler.diagnostics);
  LinkResult same = link(vs, "#version 330 core\nstruct Light { vec3 position; vec3 color; };\nuniform Light light;\n"
                             "uniform sampler2D tex;\nout vec4 c;\nvoid main() { c = texture(tex, light.color.xy); }\n");
  EXPECT_TRUE(same.ok) << formatDiagnostics(same.diagnostics);
}

}  // namespace pipette::frontend::test
