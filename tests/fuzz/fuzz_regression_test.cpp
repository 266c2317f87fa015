// Replays, on the normal build, every input kept for the fuzz targets through the same entry
// functions libFuzzer calls: the seeds in tests/fuzz/seeds/<target>/ and each input that once
// crashed a target in tests/fuzz/regressions/<target>/ (see docs in tests/fuzz/README.md).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/fuzz/fuzz_entries.hpp"

namespace pipette::fuzz {

// Test names and failure messages show the target's name.
void PrintTo(const Target& target, std::ostream* os) { *os << target.name; }

namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every file under tests/fuzz/<kind>/<target>/, sorted so failures read the same each run.
std::vector<fs::path> inputsOf(const std::string& kind, std::string_view target) {
  fs::path dir = fs::path(PIPETTE_SOURCE_DIR) / "tests/fuzz" / kind / std::string(target);
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

class FuzzInputs : public testing::TestWithParam<Target> {};

// A crash or sanitizer report ends the test process (ctest shows it); any exception other than
// the reader's own documented error escapes the entry and fails here.
TEST_P(FuzzInputs, EveryKeptInputEndsWithoutCrashOrStrayException) {
  const Target& target = GetParam();
  std::vector<fs::path> files = inputsOf("seeds", target.name);
  std::vector<fs::path> regressions = inputsOf("regressions", target.name);
  files.insert(files.end(), regressions.begin(), regressions.end());
  ASSERT_FALSE(files.empty()) << "no seed or regression input for " << target.name;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    std::vector<uint8_t> bytes = readBytes(file);
    EXPECT_NO_THROW(target.entry(bytes));
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzInputs, testing::ValuesIn(fuzzTargets().begin(), fuzzTargets().end()),
                         [](const testing::TestParamInfo<Target>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace pipette::fuzz
