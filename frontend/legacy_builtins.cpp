// The table of legacy names (data) and its lookups. Roles follow the GLSL 1.20 specification,
// section 7 (built-in variables), with everything fixed-function state becomes a loose uniform.
#include "frontend/legacy_builtins.hpp"

#include <array>

namespace pipette::frontend {

namespace {

using R = LegacyRole;

constexpr std::string_view kLightSourceBody =
    "{ highp vec4 ambient; highp vec4 diffuse; highp vec4 specular; highp vec4 position; "
    "highp vec4 halfVector; highp vec3 spotDirection; highp float spotExponent; highp float spotCutoff; "
    "highp float spotCosCutoff; highp float constantAttenuation; highp float linearAttenuation; "
    "highp float quadraticAttenuation; }";
constexpr std::string_view kMaterialBody =
    "{ highp vec4 emission; highp vec4 ambient; highp vec4 diffuse; highp vec4 specular; "
    "highp float shininess; }";
constexpr std::string_view kPointBody =
    "{ highp float size; highp float sizeMin; highp float sizeMax; highp float fadeThresholdSize; "
    "highp float distanceConstantAttenuation; highp float distanceLinearAttenuation; "
    "highp float distanceQuadraticAttenuation; }";
constexpr std::string_view kFogBody =
    "{ highp vec4 color; highp float density; highp float start; highp float end; highp float scale; }";

// Shadow lookups return vec4(r, r, r, 1): GL_DEPTH_TEXTURE_MODE = GL_LUMINANCE, the GL default.
// They (and every texture lookup when `texture` is a student's variable) become preamble
// functions (legacy_texture_wrappers.hpp), since they take an optional bias a macro cannot.
constexpr LegacyBuiltin kTable[] = {
    // Struct types used by the fixed-function uniforms.
    {"gl_LightSourceParameters", "pipette_LightSourceParameters", R::Struct, R::Struct, kLightSourceBody},
    {"gl_MaterialParameters", "pipette_MaterialParameters", R::Struct, R::Struct, kMaterialBody},
    {"gl_PointParameters", "pipette_PointParameters", R::Struct, R::Struct, kPointBody},
    {"gl_FogParameters", "pipette_FogParameters", R::Struct, R::Struct, kFogBody},
    {"gl_DepthRangeParameters", "pipette_DepthRangeParameters", R::Struct, R::Struct,
     "{ highp float near; highp float far; highp float diff; }"},
    {"gl_LightModelParameters", "pipette_LightModelParameters", R::Struct, R::Struct, "{ highp vec4 ambient; }"},
    {"gl_LightModelProducts", "pipette_LightModelProducts", R::Struct, R::Struct, "{ highp vec4 sceneColor; }"},
    {"gl_LightProducts", "pipette_LightProducts", R::Struct, R::Struct,
     "{ highp vec4 ambient; highp vec4 diffuse; highp vec4 specular; }"},
    // Vertex attributes.
    {"gl_Vertex", "pipette_Vertex", R::Input, R::None, "vec4"},
    {"gl_Normal", "pipette_Normal", R::Input, R::None, "vec3"},
    {"gl_Color", "pipette_Color", R::Input, R::Input, "vec4"},  // FS: fed by gl_FrontColor/gl_BackColor
    {"gl_SecondaryColor", "pipette_SecondaryColor", R::Input, R::Input, "vec4"},
    {"gl_MultiTexCoord0", "pipette_MultiTexCoord0", R::Input, R::None, "vec4"},
    {"gl_MultiTexCoord1", "pipette_MultiTexCoord1", R::Input, R::None, "vec4"},
    {"gl_MultiTexCoord2", "pipette_MultiTexCoord2", R::Input, R::None, "vec4"},
    {"gl_MultiTexCoord3", "pipette_MultiTexCoord3", R::Input, R::None, "vec4"},
    {"gl_MultiTexCoord4", "pipette_MultiTexCoord4", R::Input, R::None, "vec4"},
    {"gl_MultiTexCoord5", "pipette_MultiTexCoord5", R::Input, R::None, "vec4"},
    {"gl_MultiTexCoord6", "pipette_MultiTexCoord6", R::Input, R::None, "vec4"},
    {"gl_MultiTexCoord7", "pipette_MultiTexCoord7", R::Input, R::None, "vec4"},
    {"gl_FogCoord", "pipette_FogCoord", R::Input, R::None, "float"},
    // Fixed-function state, as loose uniforms (members of gl_DefaultUniformBlock).
    {"gl_ModelViewMatrix", "pipette_ModelViewMatrix", R::Uniform, R::Uniform, "mat4"},
    {"gl_ProjectionMatrix", "pipette_ProjectionMatrix", R::Uniform, R::Uniform, "mat4"},
    {"gl_ModelViewProjectionMatrix", "pipette_ModelViewProjectionMatrix", R::Uniform, R::Uniform, "mat4"},
    {"gl_TextureMatrix", "pipette_TextureMatrix", R::Uniform, R::Uniform, "mat4", 8},
    {"gl_NormalMatrix", "pipette_NormalMatrix", R::Uniform, R::Uniform, "mat3"},
    {"gl_ModelViewMatrixInverse", "pipette_ModelViewMatrixInverse", R::Uniform, R::Uniform, "mat4"},
    {"gl_ProjectionMatrixInverse", "pipette_ProjectionMatrixInverse", R::Uniform, R::Uniform, "mat4"},
    {"gl_ModelViewProjectionMatrixInverse", "pipette_ModelViewProjectionMatrixInverse", R::Uniform, R::Uniform, "mat4"},
    {"gl_TextureMatrixInverse", "pipette_TextureMatrixInverse", R::Uniform, R::Uniform, "mat4", 8},
    {"gl_ModelViewMatrixTranspose", "pipette_ModelViewMatrixTranspose", R::Uniform, R::Uniform, "mat4"},
    {"gl_ProjectionMatrixTranspose", "pipette_ProjectionMatrixTranspose", R::Uniform, R::Uniform, "mat4"},
    {"gl_ModelViewProjectionMatrixTranspose", "pipette_ModelViewProjectionMatrixTranspose", R::Uniform, R::Uniform, "mat4"},
    {"gl_TextureMatrixTranspose", "pipette_TextureMatrixTranspose", R::Uniform, R::Uniform, "mat4", 8},
    {"gl_ModelViewMatrixInverseTranspose", "pipette_ModelViewMatrixInverseTranspose", R::Uniform, R::Uniform, "mat4"},
    {"gl_ProjectionMatrixInverseTranspose", "pipette_ProjectionMatrixInverseTranspose", R::Uniform, R::Uniform, "mat4"},
    {"gl_ModelViewProjectionMatrixInverseTranspose", "pipette_ModelViewProjectionMatrixInverseTranspose", R::Uniform, R::Uniform, "mat4"},
    {"gl_TextureMatrixInverseTranspose", "pipette_TextureMatrixInverseTranspose", R::Uniform, R::Uniform, "mat4", 8},
    {"gl_NormalScale", "pipette_NormalScale", R::Uniform, R::Uniform, "float"},
    {"gl_ClipPlane", "pipette_ClipPlane", R::Uniform, R::Uniform, "vec4", 8},
    {"gl_Point", "pipette_Point", R::Uniform, R::Uniform, "pipette_PointParameters", 0, -1, "gl_PointParameters"},
    {"gl_FrontMaterial", "pipette_FrontMaterial", R::Uniform, R::Uniform, "pipette_MaterialParameters", 0, -1, "gl_MaterialParameters"},
    {"gl_BackMaterial", "pipette_BackMaterial", R::Uniform, R::Uniform, "pipette_MaterialParameters", 0, -1, "gl_MaterialParameters"},
    {"gl_LightSource", "pipette_LightSource", R::Uniform, R::Uniform, "pipette_LightSourceParameters", 8, -1, "gl_LightSourceParameters"},
    {"gl_LightModel", "pipette_LightModel", R::Uniform, R::Uniform, "pipette_LightModelParameters", 0, -1, "gl_LightModelParameters"},
    {"gl_FrontLightModelProduct", "pipette_FrontLightModelProduct", R::Uniform, R::Uniform, "pipette_LightModelProducts", 0, -1, "gl_LightModelProducts"},
    {"gl_BackLightModelProduct", "pipette_BackLightModelProduct", R::Uniform, R::Uniform, "pipette_LightModelProducts", 0, -1, "gl_LightModelProducts"},
    {"gl_FrontLightProduct", "pipette_FrontLightProduct", R::Uniform, R::Uniform, "pipette_LightProducts", 8, -1, "gl_LightProducts"},
    {"gl_BackLightProduct", "pipette_BackLightProduct", R::Uniform, R::Uniform, "pipette_LightProducts", 8, -1, "gl_LightProducts"},
    {"gl_TextureEnvColor", "pipette_TextureEnvColor", R::Uniform, R::Uniform, "vec4", 8},
    {"gl_EyePlaneS", "pipette_EyePlaneS", R::Uniform, R::Uniform, "vec4", 8},
    {"gl_EyePlaneT", "pipette_EyePlaneT", R::Uniform, R::Uniform, "vec4", 8},
    {"gl_EyePlaneR", "pipette_EyePlaneR", R::Uniform, R::Uniform, "vec4", 8},
    {"gl_EyePlaneQ", "pipette_EyePlaneQ", R::Uniform, R::Uniform, "vec4", 8},
    {"gl_ObjectPlaneS", "pipette_ObjectPlaneS", R::Uniform, R::Uniform, "vec4", 8},
    {"gl_ObjectPlaneT", "pipette_ObjectPlaneT", R::Uniform, R::Uniform, "vec4", 8},
    {"gl_ObjectPlaneR", "pipette_ObjectPlaneR", R::Uniform, R::Uniform, "vec4", 8},
    {"gl_ObjectPlaneQ", "pipette_ObjectPlaneQ", R::Uniform, R::Uniform, "vec4", 8},
    // Not legacy, but glslang's Vulkan mode has no gl_DepthRange: the pipeline fills it.
    {"gl_DepthRange", "pipette_DepthRange", R::Uniform, R::Uniform, "pipette_DepthRangeParameters", 0, -1, "gl_DepthRangeParameters"},
    {"gl_Fog", "pipette_Fog", R::Uniform, R::Uniform, "pipette_FogParameters", 0, -1, "gl_FogParameters"},
    // Varyings: vertex outputs, fragment inputs.
    {"gl_FrontColor", "pipette_FrontColor", R::Output, R::None, "vec4"},
    {"gl_BackColor", "pipette_BackColor", R::Output, R::None, "vec4"},
    {"gl_FrontSecondaryColor", "pipette_FrontSecondaryColor", R::Output, R::None, "vec4"},
    {"gl_BackSecondaryColor", "pipette_BackSecondaryColor", R::Output, R::None, "vec4"},
    {"gl_TexCoord", "pipette_TexCoord", R::Output, R::Input, "vec4", 8},
    {"gl_FogFragCoord", "pipette_FogFragCoord", R::Output, R::Input, "float"},
    {"gl_ClipVertex", "pipette_ClipVertex", R::Output, R::None, "vec4"},
    // Fragment outputs.
    {"gl_FragColor", "pipette_FragColor", R::None, R::Output, "vec4", 0, 0},
    {"gl_FragData", "pipette_FragData", R::None, R::Output, "vec4", 8, 0},
    // Implementation constants the core profile dropped.
    {"gl_MaxLights", "8", R::Constant, R::Constant, ""},
    {"gl_MaxClipPlanes", "8", R::Constant, R::Constant, ""},
    {"gl_MaxTextureUnits", "8", R::Constant, R::Constant, ""},
    {"gl_MaxTextureCoords", "8", R::Constant, R::Constant, ""},
    // Functions: macros onto the core functions (texture1D... are type names in Vulkan GLSL).
    {"ftransform", "() (pipette_ModelViewProjectionMatrix * pipette_Vertex)", R::Function, R::None, "", 0, -1,
     "gl_Vertex gl_ModelViewProjectionMatrix"},
    {"texture1D", " texture", R::Function, R::Function, ""},
    {"texture2D", " texture", R::Function, R::Function, ""},
    {"texture3D", " texture", R::Function, R::Function, ""},
    {"textureCube", " texture", R::Function, R::Function, ""},
    {"texture1DProj", " textureProj", R::Function, R::Function, ""},
    {"texture2DProj", " textureProj", R::Function, R::Function, ""},
    {"texture3DProj", " textureProj", R::Function, R::Function, ""},
    {"texture1DLod", " textureLod", R::Function, R::Function, ""},
    {"texture2DLod", " textureLod", R::Function, R::Function, ""},
    {"texture3DLod", " textureLod", R::Function, R::Function, ""},
    {"textureCubeLod", " textureLod", R::Function, R::Function, ""},
    {"texture1DProjLod", " textureProjLod", R::Function, R::Function, ""},
    {"texture2DProjLod", " textureProjLod", R::Function, R::Function, ""},
    {"texture3DProjLod", " textureProjLod", R::Function, R::Function, ""},
    {"shadow1D", " pipette_shadow1D", R::Function, R::Function, ""},
    {"shadow2D", " pipette_shadow2D", R::Function, R::Function, ""},
    {"shadow1DProj", " pipette_shadow1DProj", R::Function, R::Function, ""},
    {"shadow2DProj", " pipette_shadow2DProj", R::Function, R::Function, ""},
    {"shadow1DLod", " pipette_shadow1DLod", R::Function, R::Function, ""},
    {"shadow2DLod", " pipette_shadow2DLod", R::Function, R::Function, ""},
    {"shadow1DProjLod", " pipette_shadow1DProjLod", R::Function, R::Function, ""},
    {"shadow2DProjLod", " pipette_shadow2DProjLod", R::Function, R::Function, ""},
};

}  // namespace

std::span<const LegacyBuiltin> legacyBuiltins() { return kTable; }

const LegacyBuiltin* findLegacyBuiltin(std::string_view glName) {
  for (const LegacyBuiltin& b : kTable)
    if (b.glName == glName) return &b;
  return nullptr;
}

const LegacyBuiltin* findLegacyByLoweredName(std::string_view loweredName) {
  if (!loweredName.starts_with("pipette_")) return nullptr;
  for (const LegacyBuiltin& b : kTable)
    if (b.loweredName == loweredName) return &b;
  return nullptr;
}

LegacyRole legacyRole(const LegacyBuiltin& builtin, ShaderStage stage) {
  return stage == ShaderStage::Vertex ? builtin.vertexRole : builtin.fragmentRole;
}

std::string legacyDisplayName(std::string_view spirvName) {
  size_t end = spirvName.find_first_of(".[");
  std::string_view head = spirvName.substr(0, end);
  const LegacyBuiltin* b = findLegacyByLoweredName(head);
  if (!b) return std::string(spirvName);
  std::string out(b->glName);
  if (end != std::string_view::npos) out += spirvName.substr(end);
  return out;
}

}  // namespace pipette::frontend
