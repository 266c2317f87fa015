// A conformance expectations list, as Mesa's CI keeps them: one line per file expected not to
// pass, `path<TAB>result<TAB>reason` (result: fail, error or skip; # comments). Every other
// file is expected to pass. Comparing results to it finds unexpected failures and passes.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/shader_test/shader_test_runner.hpp"

namespace pipette::shader_test {

struct Expectation {
  TestStatus status = TestStatus::Pass;
  std::string reason;
  int line = 0;
};

struct Expectations {
  std::map<std::string, Expectation> byPath;
  TestStatus expected(const std::string& path) const;
};

// Parses the file; on a malformed line returns nullopt and says why in *error (file:line).
std::optional<Expectations> readExpectations(const std::string& path, std::string* error);

// One line per file whose result differs: "unexpected fail: path (expected pass): message".
std::vector<std::string> compareWithExpectations(const Expectations& expectations,
                                                 const std::vector<std::string>& paths,
                                                 const std::vector<TestResult>& results);

}  // namespace pipette::shader_test
