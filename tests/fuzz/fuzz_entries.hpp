// The fuzz targets' entry functions: one byte string in, through one reader or stage of
// Pipette. libFuzzer calls them from fuzz_target_main.cpp (build-fuzz), and the regression
// test replays every input kept in tests/fuzz/regressions/ through the same function.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace pipette::fuzz {

using Bytes = std::span<const uint8_t>;

// Each returns normally for every input, valid or not: a bad input must end in the reader's
// own documented error (which the entry catches), never a crash, a sanitizer report or any
// other exception (which the entry lets through, so libFuzzer reports it).
void fuzzGlslFrontend(Bytes input);    // byte 0 picks the stage, the rest is the GLSL text
void fuzzSpirvInterpreter(Bytes input); // SPIR-V words; valid modules are decoded and run
void fuzzObjReader(Bytes input);
void fuzzPngReader(Bytes input);
void fuzzJpegReader(Bytes input);
void fuzzSceneParser(Bytes input);
void fuzzShaderTestParser(Bytes input);

using Entry = void (*)(Bytes);
struct Target {
  std::string_view name;  // as scripts/fuzz.sh and tests/fuzz/regressions/<name>/ spell it
  Entry entry;
};
// Every target, in the order above.
std::span<const Target> fuzzTargets();
// The target named `name`, or nullptr.
const Target* findFuzzTarget(std::string_view name);

}  // namespace pipette::fuzz
