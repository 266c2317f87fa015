// The table of fuzz targets by name (fuzz_entries.hpp), for the regression test. The libFuzzer
// executables do not use it: each calls its one entry, and links only what that entry reaches.
#include "tests/fuzz/fuzz_entries.hpp"

namespace pipette::fuzz {

std::span<const Target> fuzzTargets() {
  static constexpr Target kTargets[] = {
      {"glsl_frontend", fuzzGlslFrontend}, {"spirv_interpreter", fuzzSpirvInterpreter},
      {"obj_reader", fuzzObjReader},       {"png_reader", fuzzPngReader},
      {"jpeg_reader", fuzzJpegReader},     {"scene_parser", fuzzSceneParser},
      {"shader_test_parser", fuzzShaderTestParser},
  };
  return kTargets;
}

const Target* findFuzzTarget(std::string_view name) {
  for (const Target& t : fuzzTargets())
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace pipette::fuzz
