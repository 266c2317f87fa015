// Every dialect students write compiles unchanged: 330 core ... 460 with loose uniforms,
// 300 es / 310 es / 100, and legacy 110-130 (or no #version) with the compatibility built-ins,
// which come out under the pipette_ names of the contract in legacy_builtins.hpp.
#include <gtest/gtest.h>

#include "tests/frontend/helpers/test_util.hpp"

namespace pipette::frontend::test {

namespace {

void expectCompiles(const CompiledShader& s) {
  EXPECT_TRUE(s.ok) << allDiagnostics(s);
  EXPECT_FALSE(s.spirv.empty());
  EXPECT_EQ(s.spirv.empty() ? 0u : s.spirv[0], 0x07230203u);
}

}  // namespace

TEST(Dialects, Core330PhongWithLooseUniformsAndNoLocations) {
  CompiledShader vs = compileVs(R"(#version 330 core
in vec3 aPosition;
in vec3 aNormal;
uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;
out vec3 vNormal;
out vec3 vPos;
void main() {
  vec4 p = uModelView * vec4(aPosition, 1.0);
  vPos = p.xyz;
  vNormal = uNormalMatrix * aNormal;
  gl_Position = uProjection * p;
}
)");
  expectCompiles(vs);
  // Inputs without layout(location) still get distinct locations.
  ASSERT_NE(vs.reflection.findInput("aPosition"), nullptr);
  EXPECT_NE(vs.reflection.findInput("aPosition")->location, vs.reflection.findInput("aNormal")->location);
  CompiledShader fs = compileFs(R"(#version 330 core
in vec3 vNormal;
in vec3 vPos;
uniform vec3 uLightDir;
uniform float uShininess;
out vec4 fragColor;
void main() {
  vec3 n = normalize(vNormal);
  vec3 h = normalize(normalize(uLightDir) + normalize(-vPos));
  float s = pow(max(dot(n, h), 0), 32);    // int -> float conversions, desktop rules
  fragColor = vec4(vec3(max(0, dot(n, uLightDir)) + s * uShininess), 1.0);
}
)");
  expectCompiles(fs);
  EXPECT_EQ(fs.glslVersion, 330);
}

TEST(Dialects, DesktopVersions400To460) {
  for (const char* v : {"400", "410", "420 core", "430", "440", "450", "460 core"}) {
    CompiledShader s = compileFs(std::string("#version ") + v +
                                 "\nuniform vec4 uColor;\nout vec4 c;\nvoid main() { c = uColor * pow(2.0, 3); }\n");
    EXPECT_TRUE(s.ok) << v << "\n" << allDiagnostics(s);
  }
}

TEST(Dialects, Es300WebGl2Style) {
  expectCompiles(compileVs("#version 300 es\nin vec3 aPos;\nuniform mat4 uMvp;\nout vec2 vUv;\n"
                           "void main() { vUv = aPos.xy; gl_Position = uMvp * vec4(aPos, 1.0); }\n"));
  expectCompiles(compileFs("#version 300 es\nprecision mediump float;\nin vec2 vUv;\nuniform sampler2D uTex;\n"
                           "out vec4 outColor;\nvoid main() { outColor = texture(uTex, vUv); }\n"));
}

TEST(Dialects, Es310) {
  expectCompiles(compileFs("#version 310 es\nprecision highp float;\nlayout(location = 0) out vec4 o;\n"
                           "uniform float uT;\nvoid main() { o = vec4(sin(uT)); }\n"));
}

TEST(Dialects, Es100WebGl1Style) {
  CompiledShader vs = compileVs(R"(#version 100
attribute vec3 aPosition;
attribute vec2 aUv;
uniform mat4 uMvp;
varying vec2 vUv;
void main() { vUv = aUv; gl_Position = uMvp * vec4(aPosition, 1.0); gl_PointSize = 2.0; }
)");
  expectCompiles(vs);
  CompiledShader fs = compileFs(R"(// Book of Shaders style: comments before #version are allowed in GLSL ES 1.00
#version 100
#extension GL_OES_standard_derivatives : enable
precision mediump float;
uniform sampler2D uTex;
uniform samplerCube uEnv;
varying vec2 vUv;
void main() {
  vec4 c = texture2D(uTex, vUv) + textureCube(uEnv, vec3(vUv, 1.0)) + texture2DProj(uTex, vec3(vUv, 1.0));
  gl_FragColor = c * fwidth(vUv.x) + vec4(gl_FragCoord.xy, 0.0, 1.0);
}
)");
  expectCompiles(fs);
  EXPECT_TRUE(fs.es);
  EXPECT_NE(fs.reflection.findOutput("pipette_FragColor"), nullptr);
}

TEST(Dialects, Es100GlFragDataAndNoVersion) {
  expectCompiles(compileFs("#version 100\nprecision mediump float;\nvoid main() { gl_FragData[0] = vec4(1.0); }\n"));
}

TEST(Dialects, NoVersionLegacyVertexShader) {
  CompiledShader s = compileVs("void main() { gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex; }\n");
  expectCompiles(s);
  const StageVariable* vertex = s.reflection.findInput("pipette_Vertex");
  ASSERT_NE(vertex, nullptr);
  EXPECT_EQ(vertex->displayName, "gl_Vertex");
  EXPECT_EQ(vertex->typeName, "vec4");
  EXPECT_TRUE(vertex->legacy);
  const UniformVariable* mvp = s.reflection.findUniform("pipette_ModelViewProjectionMatrix");
  ASSERT_NE(mvp, nullptr);
  EXPECT_EQ(mvp->blockName, "gl_DefaultUniformBlock");
  EXPECT_EQ(mvp->displayName, "gl_ModelViewProjectionMatrix");
  EXPECT_EQ(s.reflection.findUniform("gl_ModelViewProjectionMatrix"), mvp);
}

TEST(Dialects, Legacy110AttributesVaryingsAndMatrices) {
  CompiledShader vs = compileVs(R"(#version 110
attribute vec4 aExtra;
varying vec4 vColor;
void main() {
  vec4 eye = gl_ModelViewMatrix * gl_Vertex;
  vec3 n = gl_NormalMatrix * gl_Normal;
  vColor = gl_Color + gl_SecondaryColor + aExtra * vec4(n, 1.0) * gl_FogCoord;
  gl_FrontColor = gl_Color;
  gl_BackColor = gl_SecondaryColor;
  gl_FrontSecondaryColor = vec4(0.5);
  gl_BackSecondaryColor = vec4(0.25);
  gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;
  gl_TexCoord[1] = gl_MultiTexCoord1 + gl_MultiTexCoord2 + gl_MultiTexCoord3 + gl_MultiTexCoord4
                 + gl_MultiTexCoord5 + gl_MultiTexCoord6 + gl_MultiTexCoord7;
  gl_FogFragCoord = abs(eye.z);
  gl_ClipVertex = eye;
  gl_Position = gl_ProjectionMatrix * eye;
}
)");
  expectCompiles(vs);
  const Reflection& r = vs.reflection;
  for (const char* in : {"pipette_Vertex", "pipette_Normal", "pipette_Color", "pipette_SecondaryColor",
                         "pipette_FogCoord", "pipette_MultiTexCoord0", "pipette_MultiTexCoord3", "pipette_MultiTexCoord7"})
    EXPECT_NE(r.findInput(in), nullptr) << in;
  for (const char* out : {"pipette_FrontColor", "pipette_BackColor", "pipette_FrontSecondaryColor",
                          "pipette_BackSecondaryColor", "pipette_TexCoord", "pipette_FogFragCoord", "pipette_ClipVertex"})
    EXPECT_NE(r.findOutput(out), nullptr) << out;
  EXPECT_EQ(r.findOutput("pipette_TexCoord")->typeName, "vec4[8]");
  EXPECT_EQ(r.findInput("pipette_Normal")->typeName, "vec3");
  EXPECT_EQ(r.findInput("pipette_FogCoord")->typeName, "float");
  for (const char* u : {"pipette_ModelViewMatrix", "pipette_ProjectionMatrix", "pipette_NormalMatrix", "pipette_TextureMatrix"})
    EXPECT_NE(r.findUniform(u), nullptr) << u;
  EXPECT_EQ(r.findUniform("pipette_NormalMatrix")->typeName, "mat3");
  EXPECT_EQ(r.findUniform("pipette_TextureMatrix")->arraySize, 8);
  // A real built-in stays a SPIR-V BuiltIn.
  EXPECT_EQ(r.findOutput("gl_Position")->builtIn, "Position");
}

TEST(Dialects, Legacy120InverseAndTransposeMatricesAndFtransform) {
  CompiledShader vs = compileVs(R"(#version 120
void main() {
  mat4 m = gl_ModelViewMatrixInverse * gl_ProjectionMatrixInverse * gl_ModelViewProjectionMatrixInverse
         * gl_ModelViewMatrixTranspose * gl_ProjectionMatrixTranspose * gl_ModelViewProjectionMatrixTranspose
         * gl_ModelViewMatrixInverseTranspose * gl_ProjectionMatrixInverseTranspose
         * gl_ModelViewProjectionMatrixInverseTranspose
         * gl_TextureMatrixInverse[1] * gl_TextureMatrixTranspose[2] * gl_TextureMatrixInverseTranspose[3];
  gl_TexCoord[0] = m * gl_ClipPlane[0] * gl_LightSource[0].diffuse;
  gl_Position = ftransform();
}
)");
  expectCompiles(vs);
  const Reflection& r = vs.reflection;
  EXPECT_NE(r.findInput("pipette_Vertex"), nullptr);  // ftransform() reads gl_Vertex
  EXPECT_NE(r.findUniform("pipette_ModelViewProjectionMatrix"), nullptr);
  EXPECT_NE(r.findUniform("pipette_TextureMatrixInverseTranspose"), nullptr);
  EXPECT_NE(r.findUniform("pipette_ClipPlane"), nullptr);
  const UniformVariable* diffuse = r.findUniform("gl_LightSource[0].diffuse");
  ASSERT_NE(diffuse, nullptr);
  EXPECT_EQ(diffuse->name, "pipette_LightSource[0].diffuse");
}

TEST(Dialects, Legacy120FragmentBuiltInsAndTextureFunctions) {
  CompiledShader fs = compileFs(R"(#version 120
uniform sampler1D t1;
uniform sampler2D t2;
uniform sampler3D t3;
uniform samplerCube tc;
uniform sampler1DShadow s1;
uniform sampler2DShadow s2;
void main() {
  vec4 c = texture1D(t1, 0.5) + texture2D(t2, gl_TexCoord[0].xy) + texture3D(t3, vec3(0.5)) + textureCube(tc, vec3(1.0));
  c += texture1DProj(t1, vec2(0.5, 1.0)) + texture2DProj(t2, vec3(0.5, 0.5, 1.0)) + texture3DProj(t3, vec4(1.0));
  c += shadow1D(s1, vec3(0.5)) + shadow2D(s2, vec3(0.5)) + shadow2DProj(s2, vec4(0.5)) + shadow1DProj(s1, vec4(0.5));
  c += shadow2D(s2, vec3(0.5), 1.0) + shadow1DProj(s1, vec4(0.5), 0.5) + texture2D(t2, vec2(0.5), 2.0);  // with bias
  gl_FragColor = c * gl_Color + gl_SecondaryColor * gl_FogFragCoord;
}
)");
  expectCompiles(fs);
  const Reflection& r = fs.reflection;
  EXPECT_NE(r.findInput("pipette_Color"), nullptr);
  EXPECT_NE(r.findInput("pipette_SecondaryColor"), nullptr);
  EXPECT_NE(r.findInput("pipette_TexCoord"), nullptr);
  EXPECT_NE(r.findInput("pipette_FogFragCoord"), nullptr);
  const StageVariable* color = r.findOutput("pipette_FragColor");
  ASSERT_NE(color, nullptr);
  EXPECT_EQ(color->location, 0);
  ASSERT_EQ(r.samplers.size(), 6u);
  EXPECT_TRUE(r.findSampler("s2")->shadow);
  EXPECT_EQ(r.findSampler("tc")->dimension, SamplerDim::Cube);
}

TEST(Dialects, LegacyLodFunctionsInTheVertexShader) {
  expectCompiles(compileVs(R"(#version 120
uniform sampler2D t2;
uniform sampler2DShadow s2;
uniform sampler1D t1;
uniform sampler3D t3;
uniform samplerCube tc;
void main() {
  gl_FrontColor = texture2DLod(t2, vec2(0.5), 0.0) + shadow2DLod(s2, vec3(0.5), 0.0)
                + texture1DLod(t1, 0.5, 1.0) + texture3DLod(t3, vec3(0.5), 0.0) + textureCubeLod(tc, vec3(1.0), 0.0)
                + texture2DProjLod(t2, vec4(1.0), 0.0) + shadow2DProjLod(s2, vec4(0.5), 0.0);
  gl_Position = gl_Vertex;
}
)"));
}

TEST(Dialects, Legacy130GlFragDataAndInOut) {
  CompiledShader fs = compileFs("#version 130\nin vec3 vN;\nvoid main() { gl_FragData[0] = vec4(vN, 1.0); "
                                "gl_FragData[1] = vec4(1.0); }\n");
  expectCompiles(fs);
  const StageVariable* data = fs.reflection.findOutput("pipette_FragData");
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(data->location, 0);
  EXPECT_EQ(data->typeName, "vec4[8]");
  EXPECT_EQ(data->displayName, "gl_FragData");
}

TEST(Dialects, RedeclaredLegacyVaryingKeepsTheStudentsQualifiers) {
  CompiledShader vs = compileVs("#version 130\nflat out vec4 gl_FrontColor;\n"
                                "void main() { gl_FrontColor = vec4(1.0); gl_Position = ftransform(); }\n");
  expectCompiles(vs);
  EXPECT_EQ(vs.reflection.findOutput("pipette_FrontColor")->interpolation, Interpolation::Flat);
  CompiledShader fs = compileFs("#version 120\nvarying vec4 gl_TexCoord[2];\n"
                                "void main() { gl_FragColor = gl_TexCoord[1]; }\n");
  expectCompiles(fs);
  EXPECT_EQ(fs.reflection.findInput("pipette_TexCoord")->typeName, "vec4[2]");
}

TEST(Dialects, CompatibilityProfile) {
  expectCompiles(compileFs("#version 150 compatibility\nvoid main() { gl_FragColor = gl_Color; }\n"));
}

TEST(Dialects, RealBuiltInsStayBuiltIns) {
  CompiledShader fs = compileFs(R"(#version 330 core
out vec4 c;
void main() {
  c = vec4(gl_FragCoord.xy, gl_FrontFacing ? 1.0 : 0.0, gl_PointCoord.x);
  gl_FragDepth = 0.5;
}
)");
  expectCompiles(fs);
  const Reflection& r = fs.reflection;
  EXPECT_EQ(r.findInput("gl_FragCoord")->builtIn, "FragCoord");
  EXPECT_EQ(r.findInput("gl_FrontFacing")->builtIn, "FrontFacing");
  EXPECT_EQ(r.findOutput("gl_FragDepth")->builtIn, "FragDepth");
  EXPECT_FALSE(r.originUpperLeft);  // OpenGL's gl_FragCoord convention
  EXPECT_TRUE(r.depthReplacing);
  std::vector<std::string> used = r.builtInsUsed;
  EXPECT_NE(std::find(used.begin(), used.end(), "gl_FragCoord"), used.end());
  CompiledShader vs = compileVs("#version 330 core\nout float vId;\nvoid main() { vId = float(gl_VertexID + gl_InstanceID);"
                                " gl_PointSize = 3.0; gl_ClipDistance[0] = 1.0; gl_Position = vec4(0.0); }\n");
  expectCompiles(vs);
  EXPECT_NE(std::find(vs.reflection.builtInsUsed.begin(), vs.reflection.builtInsUsed.end(), "gl_VertexID"),
            vs.reflection.builtInsUsed.end());
  EXPECT_NE(std::find(vs.reflection.builtInsUsed.begin(), vs.reflection.builtInsUsed.end(), "gl_PointSize"),
            vs.reflection.builtInsUsed.end());
}

TEST(Dialects, ExampleShadersCompileAndLink) {
  for (const char* name : {"flat", "gouraud", "phong", "lambert", "legacy/lambert", "es/textured"}) {
    std::string base = std::string("shaders/examples/") + name;
    CompiledShader vs = compileFile(base + ".vert");
    CompiledShader fs = compileFile(base + ".frag");
    EXPECT_TRUE(vs.ok) << allDiagnostics(vs);
    EXPECT_TRUE(fs.ok) << allDiagnostics(fs);
    EXPECT_TRUE(vs.diagnostics.empty() && fs.diagnostics.empty()) << allDiagnostics(vs) << allDiagnostics(fs);
  }
  CompiledShader phong = compileFile("shaders/examples/phong.vert");
  EXPECT_EQ(phong.reflection.findInput("aPosition")->location, 0);
  EXPECT_EQ(phong.reflection.findInput("aNormal")->location, 1);
  EXPECT_EQ(phong.reflection.findInput("aColor")->location, 2);
}

TEST(Dialects, OldShadersMayUseLaterKeywordsAsNames) {
  // mat4x2 (1.20), lowp (1.30), layout (1.40) and texture (a 1.30 function) are plain
  // identifiers in GLSL 1.10 and GLSL ES 1.00.
  CompiledShader fs = compileFs(R"(#version 110
uniform sampler2D texture;
varying vec2 uv;
void main() {
  float mat4x2 = 1.0;
  float lowp = 0.5;
  float layout = 0.25;
  gl_FragColor = texture2D(texture, uv) * mat4x2 * lowp * layout + texture2DProj(texture, vec3(uv, 1.0), 0.5);
}
)");
  expectCompiles(fs);
  ASSERT_EQ(fs.reflection.samplers.size(), 1u);
  EXPECT_EQ(fs.reflection.samplers[0].name, "pipette_texture");
  // No #version but a precision statement: GLSL ES 1.00, where smooth and layout are names too
  // (and flat and sampler2DShadow are reserved words).
  CompiledShader es = compileFs("precision mediump float;\nuniform sampler2D texture;\n"
                                "varying vec2 uv;\nvoid main() { float smooth = 1.0; float layout = 0.5;\n"
                                "  gl_FragColor = texture2D(texture, uv) * smooth * layout; }\n");
  expectCompiles(es);
  EXPECT_TRUE(es.es);
  CompiledShader reserved = compileFs("precision mediump float;\nvoid main() { float flat = 1.0; gl_FragColor = vec4(flat); }\n");
  EXPECT_FALSE(reserved.ok);
}

TEST(Dialects, GlDepthRangeIsAUniform) {
  CompiledShader fs = compileFs("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(gl_DepthRange.near, gl_DepthRange.far,"
                                " gl_DepthRange.diff, 1.0); }\n");
  expectCompiles(fs);
  const UniformVariable* farPlane = fs.reflection.findUniform("gl_DepthRange.far");
  ASSERT_NE(farPlane, nullptr);
  EXPECT_EQ(farPlane->name, "pipette_DepthRange.far");
  EXPECT_EQ(farPlane->offset, 4u);
}

TEST(Dialects, MessagesSpellTypesTheGlslWay) {
  CompiledShader fs = compileFs("#version 110\nvoid main() { gl_FragColor = 1.0; }\n");
  ASSERT_FALSE(fs.ok);
  EXPECT_NE(allDiagnostics(fs).find("cannot convert from 'float' to 'vec4'"), std::string::npos) << allDiagnostics(fs);
  EXPECT_EQ(allDiagnostics(fs).find("component"), std::string::npos) << allDiagnostics(fs);
}

}  // namespace pipette::frontend::test
