// Expectation lists: parsing and the comparison that makes the list only shrink — a file that
// now passes but is listed is reported as an unexpected pass.
#include "pipeline/shader_test/expectations.hpp"

#include <fstream>

namespace pipette::shader_test {

namespace {

std::optional<TestStatus> statusFromName(const std::string& s) {
  for (TestStatus t : {TestStatus::Pass, TestStatus::Fail, TestStatus::Skip, TestStatus::Error})
    if (s == statusName(t)) return t;
  return std::nullopt;
}

}  // namespace

TestStatus Expectations::expected(const std::string& path) const {
  auto it = byPath.find(path);
  return it == byPath.end() ? TestStatus::Pass : it->second.status;
}

std::optional<Expectations> readExpectations(const std::string& path, std::string* error) {
  std::ifstream in(path);
  if (!in) return *error = path + ": cannot open the expectations file", std::nullopt;
  Expectations e;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    size_t a = line.find('\t'), b = a == std::string::npos ? a : line.find('\t', a + 1);
    if (b == std::string::npos)
      return *error = path + ":" + std::to_string(number) + ": expected path<TAB>result<TAB>reason", std::nullopt;
    std::optional<TestStatus> status = statusFromName(line.substr(a + 1, b - a - 1));
    if (!status || *status == TestStatus::Pass)
      return *error = path + ":" + std::to_string(number) + ": result must be fail, error or skip", std::nullopt;
    std::string reason = line.substr(b + 1);
    if (reason.find_first_not_of(" \t") == std::string::npos)
      return *error = path + ":" + std::to_string(number) + ": every expectation needs a reason", std::nullopt;
    e.byPath[line.substr(0, a)] = Expectation{*status, reason, number};
  }
  return e;
}

std::vector<std::string> compareWithExpectations(const Expectations& expectations,
                                                 const std::vector<std::string>& paths,
                                                 const std::vector<TestResult>& results) {
  std::vector<std::string> out;
  for (size_t i = 0; i < paths.size() && i < results.size(); ++i) {
    TestStatus want = expectations.expected(paths[i]);
    TestStatus got = results[i].status;
    if (want == got) continue;
    std::string kind = got == TestStatus::Pass ? "unexpected pass" : std::string("unexpected ") + statusName(got);
    out.push_back(kind + ": " + paths[i] + " (expected " + statusName(want) + ")" +
                  (results[i].message.empty() ? "" : ": " + results[i].message));
  }
  return out;
}

}  // namespace pipette::shader_test
