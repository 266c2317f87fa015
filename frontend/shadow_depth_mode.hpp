// GL_DEPTH_TEXTURE_MODE for the legacy shadow lookups (shadow1D, shadow2DProj, ...): their vec4
// result is the comparison result r spread as the bound texture says (luminance (r,r,r,1),
// intensity (r,r,r,r), alpha (0,0,0,r), red (r,0,0,1)), which SPIR-V's scalar Dref lookups
// cannot know. The lowering gives each uniform shadow sampler a hidden int uniform
// `pipette_depthMode_<sampler>` (0 = luminance, what GL defaults to) and passes it to the
// lookup at each call; whoever binds the textures sets it (pipette shader-test from
// `texparameter ... depth_mode`).
#pragma once
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>

#include "frontend/glsl_tokens.hpp"

namespace pipette::frontend {

// The values of the hidden uniform.
enum class DepthModeCode : int32_t { Luminance = 0, Intensity = 1, Alpha = 2, Red = 3 };

// "tex" -> "pipette_depthMode_tex" (an int, or an int array as long as the sampler array).
std::string depthModeUniformName(std::string_view samplerName);
// Whether a uniform is one of those (not the student's; 0 is right for any texture that is
// not a depth texture with another mode).
bool isDepthModeUniform(std::string_view uniformName);

// Which legacy shadow lookups of a shader get the mode, and for which samplers. A lookup name
// qualifies when every use of it is a call with one argument count that the function takes,
// whose first argument is a uniform shadow sampler declared with a literal size or none
// (`tex`, `tex[1]`, `tex[i]`): the mode uniform is found by pasting that name, so a sampler
// reached any other way (a function parameter, a macro) keeps the luminance lowering.
struct DepthModeLookups {
  std::map<std::string, int, std::less<>> arity;         // "shadow2D" -> 2
  std::map<std::string, int, std::less<>> samplerArrays;  // sampler -> array size (0: none)
  bool empty() const { return arity.empty(); }
};

DepthModeLookups findDepthModeLookups(std::span<const GlslToken> tokens);

// The hidden uniforms' declarations, for the preamble (empty when none).
std::string depthModeDeclarations(const DepthModeLookups& lookups);

// `#define shadow2D(s, p) pipette_shadow2D(s, p, pipette_depthMode_##s)` for a qualifying name.
std::string depthModeMacro(std::string_view name, int arity);

// The GLSL expression a wrapper returns: the comparison result `r` as a vec4 in mode `mode`.
std::string depthModeResult(std::string_view r, std::string_view mode);

}  // namespace pipette::frontend
