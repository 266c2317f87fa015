// Test helpers: a vertex + fragment program built from source, with the diagnostics reported
// as a test failure when it does not build (an empty program is returned then), and the text
// of an example shader, so tests draw the lecture's shaders rather than copies of them.
#pragma once
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "frontend/diagnostic.hpp"
#include "pipeline/program.hpp"

namespace pipette::pipeline {

inline ShaderProgram makeProgram(const std::string& vs, const std::string& fs) {
  ProgramResult r = buildProgram({"test.vert", vs, frontend::ShaderStage::Vertex},
                                 {"test.frag", fs, frontend::ShaderStage::Fragment});
  EXPECT_TRUE(r.ok()) << frontend::formatDiagnostics(r.diagnostics);
  return r.ok() ? std::move(*r.program) : ShaderProgram{};
}

// shaders/examples/<name>, e.g. readExample("phong.frag").
inline std::string readExample(const std::string& name) {
  std::ifstream in(std::string(PIPETTE_SOURCE_DIR) + "/shaders/examples/" + name, std::ios::binary);
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_FALSE(text.empty()) << "cannot read shaders/examples/" << name;
  return text;
}

}  // namespace pipette::pipeline
