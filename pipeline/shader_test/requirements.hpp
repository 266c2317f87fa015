// The [require] section checked against what Pipette offers, reported the way a GL driver
// would: GLSL 1.10-4.60 (desktop only), GL 4.5 compatibility-profile limits, the extensions
// Pipette implements (kExtensions in requirements.cpp).
// Also the window size (SIZE, default 250x250) a file asks for.
#pragma once
#include <optional>
#include <string>

#include "pipeline/shader_test/shader_test_file.hpp"

namespace pipette::shader_test {

struct WindowSize {
  int width = 250, height = 250;
};

// nullopt when every requirement is met; else why the test is skipped ("line 3: requires
// GL_ARB_foo, which Pipette does not implement").
std::optional<std::string> unmetRequirement(const ShaderTestFile& file);

WindowSize windowSize(const ShaderTestFile& file);

// The value Pipette reports for a GL_MAX_* limit, or nullopt when it knows no such limit.
std::optional<double> pipetteLimit(const std::string& name);

}  // namespace pipette::shader_test
