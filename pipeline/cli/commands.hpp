// The commands of the `pipette` tool. Each is defined in its own <name>_command.cpp and
// receives the arguments after the command name.
#pragma once
#include <string>
#include <vector>

namespace pipette::cli {

using Args = std::vector<std::string>;

int runCompile(const Args& args);  // compile_command.cpp
int runRender(const Args& args);   // render_command.cpp
int runShaderTest(const Args& args);  // shader_test_command.cpp

}  // namespace pipette::cli
