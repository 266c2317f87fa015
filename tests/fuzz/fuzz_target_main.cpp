// libFuzzer's entry point for one target of fuzz_entries.hpp: PIPETTE_FUZZ_ENTRY names its
// entry function when the executable is built, one executable per target.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  pipette::fuzz::PIPETTE_FUZZ_ENTRY({data, size});
  return 0;
}
