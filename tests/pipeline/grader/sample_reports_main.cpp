// Writes the HTML report of every sample submission of the example assignments into a
// folder, for the browser check (tests/browser/check_html.mjs) to load in Chromium:
// with-images/ holds the reports that must show pictures, others/ the rest.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "pipeline/grader/assignment_file.hpp"
#include "pipeline/grader/html_report.hpp"
#include "pipeline/grader/submission_grader.hpp"

namespace fs = std::filesystem;
using namespace pipette::grader;

int main(int argc, char** argv) {
  if (argc != 2) return std::fprintf(stderr, "usage: grader_sample_reports OUT_DIR\n"), 2;
  fs::path out(argv[1]);
  fs::create_directories(out / "with-images"), fs::create_directories(out / "others");
  for (const char* name : {"blinn-phong", "circle-grid"}) {
    fs::path dir = fs::path(PIPETTE_SOURCE_DIR) / "shaders/assignments" / name;
    Assignment a = loadAssignmentFile(dir.string());
    ReferenceImages refs(a);
    for (const auto& e : fs::directory_iterator(dir / "submissions")) {
      SubmissionResult r = gradeSubmission(a, refs, e.path().string());
      bool images = false;
      for (const TestOutcome& t : r.tests) images = images || !t.images.empty();
      fs::path file = out / (images ? "with-images" : "others") / (std::string(name) + "-" + r.submission + ".html");
      std::ofstream(file) << htmlReport(r, {});
      std::printf("%s\n", file.c_str());
    }
  }
  return 0;
}
