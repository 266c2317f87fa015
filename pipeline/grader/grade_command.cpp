// The grade command's modes. Errors an instructor or student can fix (a bad assignment file,
// a missing folder, a broken reference) are one message on stderr and exit status 2.
#include "pipeline/grader/grade_command.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <unistd.h>

#include "pipeline/grader/assignment_file.hpp"
#include "pipeline/grader/batch_grader.hpp"
#include "pipeline/grader/data_url.hpp"
#include "pipeline/grader/html_report.hpp"
#include "pipeline/grader/submission_grader.hpp"

namespace pipette::grader {
namespace {

namespace fs = std::filesystem;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// --gradescope, --prairielearn, --classroom fix where the submission is and where the
// results go, relative to the root.
void applyLayout(GradeCommandOptions& o) {
  fs::path root(o.root);
  auto under = [&](const char* p) { return (root / p).string(); };
  switch (o.layout) {
    case PlatformLayout::None: return;
    case PlatformLayout::Gradescope:
      if (o.submission.empty()) o.submission = under("autograder/submission");
      if (o.out.empty()) o.out = under("autograder/results/results.json");
      o.format = "gradescope";
      return;
    case PlatformLayout::PrairieLearn:
      if (o.submission.empty()) o.submission = under("grade/student");
      if (o.out.empty()) o.out = under("grade/results/results.json");
      o.format = "prairielearn";
      return;
    case PlatformLayout::Classroom:
      if (o.submission.empty()) o.submission = ".";
      o.format = "classroom";
      return;
  }
}

// An output may not replace an input or a source file: the assignment's own files, the
// submission's, or anything ending like a shader, scene or assignment.
void refuseInputAsOutput(const std::string& path, const GradeCommandOptions& o) {
  if (path.empty() || path == "-") return;
  std::error_code ec;
  fs::path target = fs::weakly_canonical(path, ec);
  for (const std::string& dir : {o.assignment, o.submission, o.submissionsDir}) {
    if (dir.empty()) continue;
    fs::path input = fs::weakly_canonical(fs::is_directory(dir, ec) ? dir : fs::path(dir).parent_path().string(), ec);
    auto [end, _] = std::mismatch(input.begin(), input.end(), target.begin(), target.end());
    if (end == input.end() && fs::exists(target, ec) && !fs::is_directory(target, ec))
      throw UsageError(path + ": is one of the grader's inputs (in " + dir + "); write the results somewhere else");
  }
  std::string ext = fs::path(path).extension().string();
  for (const char* source : {".vert", ".frag", ".glsl", ".toml", ".shader_test", ".obj"})
    if (ext == source && fs::exists(path, ec))
      throw UsageError(path + ": would replace a " + ext + " file with grading results; write them somewhere else");
}

void writeOutput(const std::string& path, const std::string& bytes) {
  if (path.empty() || path == "-") {
    std::fwrite(bytes.data(), 1, bytes.size(), stdout);
    return;
  }
  fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) fs::create_directories(parent, ec);
  writeFileAtomically(path, bytes);
}

// GitHub Actions: the base64 result goes into the step's outputs as `result`.
void writeClassroom(const SubmissionResult& r, const OutputOptions& o, const std::string& out) {
  std::string encoded = base64Encode(toClassroom(r, o).dump());
  const char* github = std::getenv("GITHUB_OUTPUT");
  std::string target = !out.empty() ? out : github ? github : "";
  if (target.empty()) return (void)std::printf("result=%s\n", encoded.c_str());
  std::FILE* f = std::fopen(target.c_str(), "a");
  if (!f) throw UsageError(target + ": cannot append the result");
  std::fprintf(f, "result=%s\n", encoded.c_str());
  std::fclose(f);
}

void parseShard(const std::string& s, unsigned& index, unsigned& count) {
  unsigned k = 0, n = 0;
  char slash = 0;
  if (std::sscanf(s.c_str(), "%u%c%u", &k, &slash, &n) != 3 || slash != '/' || n == 0 || k >= n)
    throw UsageError("--shard takes K/N with 0 <= K < N, like 3/16 (Slurm: $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)");
  index = k, count = n;
}

int gradeOne(const Assignment& a, const ReferenceImages& refs, const GradeCommandOptions& o, OutputFormat format) {
  SubmissionResult r = gradeSubmission(a, refs, o.submission);
  OutputOptions out;
  out.student = o.student;
  if (o.layout == PlatformLayout::Classroom) writeClassroom(r, out, o.out);
  else writeOutput(o.out, formatResult(r, format, out));
  if (!o.report.empty()) writeOutput(o.report, htmlReport(r, out));
  if (o.layout != PlatformLayout::None) return 0;
  bool allPassed = r.gradable;
  for (const TestOutcome& t : r.tests) allPassed = allPassed && t.status == TestStatus::Passed;
  return allPassed ? 0 : 1;
}

int gradeMany(const Assignment& a, const ReferenceImages& refs, const GradeCommandOptions& o, OutputFormat format) {
  if (o.out.empty()) throw UsageError("--submissions needs --out DIR for the result files and scores.csv");
  if (!o.report.empty()) throw UsageError("--report is for one submission; a batch writes one result file per submission");
  BatchOptions b;
  b.outDir = o.out, b.format = format, b.jobs = o.jobs, b.progress = isatty(STDERR_FILENO);
  b.output.student = o.student;
  if (!o.shard.empty()) parseShard(o.shard, b.shardIndex, b.shardCount);
  std::vector<std::string> all = listSubmissions(o.submissionsDir);
  BatchSummary s = gradeBatch(a, refs, shardOf(all, b.shardIndex, b.shardCount), b);
  std::fprintf(stderr, "graded %zu submissions into %s%s\n", s.graded + s.failedToGrade, o.out.c_str(),
               s.failedToGrade ? (" (" + std::to_string(s.failedToGrade) + " could not be graded: see their result files)").c_str() : "");
  return 0;
}

int run(GradeCommandOptions o) {
  applyLayout(o);
  if (o.submissionsDir.empty()) refuseInputAsOutput(o.out, o);
  refuseInputAsOutput(o.report, o);
  if (!o.merge.empty()) {
    writeOutput(o.out, mergeBatches(o.merge));
    return 0;
  }
  OutputFormat format;
  if (!parseOutputFormat(o.format, format)) throw UsageError("--format '" + o.format + "' is not one of: text, json, gradescope, prairielearn, classroom");
  if (o.assignment.empty()) throw UsageError("usage: pipette grade ASSIGNMENT SUBMISSION_DIR (see pipette grade --help)");
  if (o.submission.empty() == o.submissionsDir.empty()) throw UsageError("give one submission folder, or --submissions DIR for a batch");
  Assignment a = loadAssignmentFile(o.assignment);
  ReferenceImages refs(a);
  return o.submissionsDir.empty() ? gradeOne(a, refs, o, format) : gradeMany(a, refs, o, format);
}

}  // namespace

int runGradeCommand(GradeCommandOptions options) {
  try {
    return run(std::move(options));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pipette grade: %s\n", e.what());
    return 2;
  }
}

}  // namespace pipette::grader
