// First light: a 330 core shader compiles to SPIR-V.
#include <gtest/gtest.h>

#include "tests/frontend/test_util.hpp"

namespace pipette::frontend::test {

TEST(Smoke, Core330Compiles) {
  CompiledShader s = compileVs("#version 330 core\nlayout(location=0) in vec3 aPosition;\nuniform mat4 uMvp;\n"
                               "void main() { gl_Position = uMvp * vec4(aPosition, 1.0); }\n");
  EXPECT_TRUE(s.ok) << allDiagnostics(s);
  EXPECT_FALSE(s.spirv.empty());
}

}  // namespace pipette::frontend::test
