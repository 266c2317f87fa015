// The GL link check between a vertex and a fragment shader, which glslang does not do: every
// fragment input the code reads must be a vertex output of the same type and interpolation, and
// a uniform declared in both must have the same type in both.
// The result says which vertex output feeds which fragment input (names and locations).
#pragma once
#include <string>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/glsl_compiler.hpp"

namespace pipette::frontend {

struct VaryingLink {
  std::string fragmentInput;      // SPIR-V name in the FS ("vColor", "pipette_Color")
  std::string vertexOutput;       // the VS output that feeds it ("vColor", "pipette_FrontColor")
  std::string backVertexOutput;   // two-sided colour: "pipette_BackColor"/"pipette_BackSecondaryColor"; else empty
  int fragmentLocation = -1;
  int vertexLocation = -1;
  int backVertexLocation = -1;
  int locationCount = 1;          // locations the varying spans (arrays, matrices)
  // An interpolation qualifier written on either side: the legacy colours then ignore
  // glShadeModel (GL 3.x compatibility profile, section 2.14.7 "Flatshading").
  bool explicitInterpolation = false;
  // A member of a user interface block (fragmentInput "Blk.member", "Blk[1].member"): the
  // block is one variable to the interpreter, so the fragment stage finds the member by its
  // location range, and the member's own qualifier gives its interpolation.
  bool blockMember = false;
  Interpolation memberInterpolation = Interpolation::Smooth;
};

struct LinkResult {
  bool ok = false;
  std::vector<Diagnostic> diagnostics;
  std::vector<VaryingLink> varyings;
};

// Matches by name; when both sides were declared with layout(location = N), by location.
// Built-in varyings (gl_Position, gl_FragCoord, ...) are not linked.
LinkResult linkStages(const CompiledShader& vertex, const CompiledShader& fragment);

}  // namespace pipette::frontend
