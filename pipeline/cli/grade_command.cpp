// `pipette grade ASSIGNMENT SUBMISSION_DIR [options]`: the autograder (docs/autograding.md).
// Parses the arguments into GradeCommandOptions; pipeline/grader does the rest.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "pipeline/cli/commands.hpp"
#include "pipeline/grader/grade_command.hpp"

namespace pipette::cli {
namespace {

constexpr const char* kUsage =
    "usage: pipette grade ASSIGNMENT SUBMISSION_DIR [options]\n"
    "       pipette grade ASSIGNMENT --submissions DIR --out DIR [--jobs N] [--shard K/N]\n"
    "       pipette grade --merge DIR... [--out scores.csv]\n"
    "       pipette grade ASSIGNMENT --gradescope | --prairielearn | --classroom [--root DIR]\n"
    "\n"
    "Grades shader submissions against an assignment file (docs/autograding.md): every test\n"
    "runs the student's shaders inside Pipette's interpreter under its limits, compares the\n"
    "picture, gives partial credit and explains what differs.\n"
    "  --format F         text (default), json, gradescope, prairielearn, classroom\n"
    "  --out FILE         where the result goes (default: standard output); a folder for a batch\n"
    "  --report FILE      also write an HTML report: expected, actual and difference images\n"
    "  --student          hide the details of tests that are not `visible` yet\n"
    "  --submissions DIR  grade every folder in DIR; writes <name>.result.json and scores.csv\n"
    "  --jobs N           submissions graded at once in a batch (default 1)\n"
    "  --shard K/N        grade the K-th (from 0) of N parts of the batch, in name order\n"
    "  --merge DIR...     join the result folders of the shards into one scores.csv\n"
    "  --gradescope       read /autograder/submission, write /autograder/results/results.json\n"
    "  --prairielearn     read /grade/student, write /grade/results/results.json\n"
    "  --classroom        grade the current folder, write `result=BASE64` to $GITHUB_OUTPUT\n"
    "  --root DIR         stands in for / in those layouts\n"
    "Exit status: 0 all tests passed (layouts, batches: results written), 1 not all passed,\n"
    "2 could not grade.\n";

bool takeValue(const Args& args, size_t& i, std::string& out) {
  if (i + 1 >= args.size()) return false;
  out = args[++i];
  return true;
}

// false with a message on stderr for a bad argument.
bool parse(const Args& args, grader::GradeCommandOptions& o, bool& help) {
  std::vector<std::string> positional;
  bool merging = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string v;
    bool ok = true;
    if (a == "--help" || a == "-h") help = true;
    else if (a == "--format") ok = takeValue(args, i, o.format);
    else if (a == "--out" || a == "-o") ok = takeValue(args, i, o.out);
    else if (a == "--report") ok = takeValue(args, i, o.report);
    else if (a == "--student") o.student = true;
    else if (a == "--submissions") ok = takeValue(args, i, o.submissionsDir);
    else if (a == "--jobs" || a == "-j") ok = takeValue(args, i, v) && (o.jobs = unsigned(std::atoi(v.c_str()))) > 0;
    else if (a == "--shard") ok = takeValue(args, i, o.shard);
    else if (a == "--merge") merging = true;
    else if (a == "--gradescope") o.layout = grader::PlatformLayout::Gradescope;
    else if (a == "--prairielearn") o.layout = grader::PlatformLayout::PrairieLearn;
    else if (a == "--classroom") o.layout = grader::PlatformLayout::Classroom;
    else if (a == "--root") ok = takeValue(args, i, o.root);
    else if (a.starts_with("-") && a != "-") return std::fprintf(stderr, "pipette grade: unknown option '%s'\n", a.c_str()), false;
    else positional.push_back(a);
    if (!ok) return std::fprintf(stderr, "pipette grade: %s needs a value (a positive number for --jobs)\n", a.c_str()), false;
  }
  if (merging) return o.merge = positional, !positional.empty() || (std::fprintf(stderr, "pipette grade: --merge needs the shards' folders\n"), false);
  if (positional.size() > 2) return std::fprintf(stderr, "pipette grade: too many arguments ('%s')\n", positional[2].c_str()), false;
  if (!positional.empty()) o.assignment = positional[0];
  if (positional.size() == 2) o.submission = positional[1];
  return true;
}

}  // namespace

int runGrade(const Args& args) {
  grader::GradeCommandOptions options;
  bool help = false;
  if (!parse(args, options, help)) return 2;
  if (help || args.empty()) {
    std::fputs(kUsage, help ? stdout : stderr);
    return help ? 0 : 2;
  }
  return grader::runGradeCommand(std::move(options));
}

}  // namespace pipette::cli
