// How a shader in a dialect glslang's SPIR-V back end refuses is lowered without editing the
// student's text: the (version, profile) glslang is forced to, and a preamble of #defines and
// declarations for the legacy names the shader uses (see legacy_builtins.hpp for the contract).
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "frontend/shader_source.hpp"
#include "frontend/source_insertion.hpp"
#include "frontend/version_directive.hpp"

namespace pipette::frontend {

struct LoweringPlan {
  bool forceVersion = false;  // parse at (version, es) instead of the #version written
  int version = 0;
  bool es = false;
  bool compatibility = false;            // unforced, no #version: the profile the text is read in
  int commentOutLine = 0;                // the #version line glslang must not see (forced versions)
  std::string preamble;                  // read by glslang before the student's first line
  std::vector<std::string> legacyNames;  // legacy gl_ names (and functions) the shader uses
  std::vector<SourceInsertion> insertions;  // array sizes, do-while braces, float literals
};

// Desktop below 330 (or no #version, or the compatibility profile) is parsed as 330 core;
// GLSL ES 1.00 and 3.00 as 3.10 es; higher where an enabled extension's functions need it
// (extension_prototypes.hpp: 4.00 for derivative control, MESA integer functions). Legacy names, `attribute` and `varying` are macros in any
// dialect, so `#version 330 core` with gl_FragColor or texture2D compiles too.
LoweringPlan planLowering(const VersionDirective& version, ShaderStage stage, std::string_view text);

// The text glslang reads: the student's, with the plan's insertions and the #version line turned
// into a comment when the version is forced (else glslang insists it come first, before the
// preamble and any comment). Lines stay where they were.
std::string textForGlslang(const LoweringPlan& plan, std::string_view text);

}  // namespace pipette::frontend
