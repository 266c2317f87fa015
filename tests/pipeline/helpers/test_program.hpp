// Test helper: a vertex + fragment program built from source, with the diagnostics reported
// as a test failure when it does not build (an empty program is returned then).
#pragma once
#include <gtest/gtest.h>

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

}  // namespace pipette::pipeline
