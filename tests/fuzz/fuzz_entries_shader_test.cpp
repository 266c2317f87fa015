// The .shader_test parser's fuzz entry (fuzz_entries.hpp): a piglit file parsed from memory.
// The parser reports every mistake in its result and throws nothing.
#include <string>

#include "pipeline/shader_test/shader_test_file.hpp"
#include "tests/fuzz/fuzz_entries.hpp"
#include "tests/fuzz/scratch_directory.hpp"

namespace pipette::fuzz {

void fuzzShaderTestParser(Bytes input) {
  std::string text(reinterpret_cast<const char*>(input.data()), input.size());
  (void)shader_test::parseShaderTest(scratch().pathOf("input.shader_test"), text);
}

}  // namespace pipette::fuzz
