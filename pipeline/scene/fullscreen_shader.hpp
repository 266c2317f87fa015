// Fragment-only rendering: a Shadertoy shader (mainImage(out vec4, in vec2)) is wrapped with
// the i* uniforms and a main() that calls it, with diagnostics mapped back to the student's
// lines; and the vertex shader that draws the full-screen quad is generated to match whatever
// varyings the fragment shader reads (v_texcoord, vUv, ...).
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/reflection.hpp"
#include "frontend/shader_source.hpp"
#include "pipeline/assets/mesh.hpp"

namespace pipette::pipeline {

// True when the code (comments aside) defines mainImage and no main.
bool isShadertoyShader(std::string_view text);

// The fragment shader as given to the frontend and the map back to the student's file.
struct WrappedFragmentShader {
  frontend::ShaderSource source;   // the student's path, the wrapped text
  bool shadertoy = false;
  int preludeLine = 0;             // the one line pipette inserted (0: none)
  int studentLines = 0;            // lines of the student's text
  std::string studentText;         // as written (for the lines diagnostics show)
};

// Wraps a Shadertoy shader (others come back unchanged): one inserted line after the
// #version line (or at the top) declares the i* uniforms the student did not declare, and a
// main() after the last line calls mainImage(color, gl_FragCoord.xy) and writes it opaque.
WrappedFragmentShader wrapFragmentShader(const frontend::ShaderSource& source);

// Moves diagnostics from the wrapped text's lines to the student's: lines after the prelude
// move up one; ones in pipette's own code are attached to the mainImage declaration.
void mapDiagnosticsToStudent(const WrappedFragmentShader& wrapped, std::vector<frontend::Diagnostic>& diagnostics);

// GLSL 3.30 for the full-screen quad: position from aPosition (clip space), and one output
// for every non-built-in input of `fragment`, filled when its name says what it is (texcoord
// / uv -> [0,1]^2 across the screen, position -> clip position, colour -> white, normal ->
// +z) and zero otherwise.
std::string fullscreenVertexShader(const frontend::Reflection& fragment);

// The clip-space quad [-1,1]^2 at z = 0 (two counter-clockwise triangles), texcoords [0,1]^2.
Mesh makeFullscreenQuad();

}  // namespace pipette::pipeline
