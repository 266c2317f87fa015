// The terminal's view of a result: the total, then one block per test with a status mark,
// its points and its indented feedback.
#include <cstdio>

#include "pipeline/grader/output_formats.hpp"
#include "pipeline/grader/text_format.hpp"

namespace pipette::grader {
namespace {

const char* mark(TestStatus s) {
  switch (s) {
    case TestStatus::Passed: return "PASS";
    case TestStatus::Failed: return "FAIL";
    case TestStatus::Error: return "ERROR";
    case TestStatus::NotRun: return "SKIP";
  }
  return "";
}

std::string indented(std::string text, const char* prefix) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  std::string out = prefix;
  for (char c : text) {
    out += c;
    if (c == '\n') out += prefix;
  }
  return out + "\n";
}

}  // namespace

std::string formatText(const SubmissionResult& r, const OutputOptions& o) {
  std::string out = r.assignment + ": " + r.submission + ": " + formatNumber(r.score) + " / " + formatNumber(r.maxScore) + " points\n";
  if (!r.formatErrors.empty()) {
    out += "\nThe submission could not be graded as it is:\n";
    for (const std::string& e : r.formatErrors) out += indented(e, "  ");
  }
  for (const TestOutcome& full : r.tests) {
    TestOutcome t = visibleOutcome(full, o);
    char head[160];
    std::snprintf(head, sizeof head, "\n[%s] %s  (%s / %s)\n", mark(t.status), t.name.c_str(), formatNumber(t.score).c_str(),
                  formatNumber(t.maxScore).c_str());
    out += head;
    // Compile errors are printed once, above, not again under every test that hit them.
    std::string text = full.formatErrors.empty() ? feedbackText(t) : t.summary + " (the errors are above)";
    if (!text.empty()) out += indented(text, "    ");
  }
  return out;
}

}  // namespace pipette::grader
