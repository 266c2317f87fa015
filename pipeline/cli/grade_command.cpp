// `pipette grade ASSIGNMENT SUBMISSION_DIR [options]`: the autograder (docs/autograding.md).
// Declares the command's options on CLI11 and fills GradeCommandOptions; pipeline/grader does
// the rest.
#include <memory>
#include <string>
#include <vector>

#include "pipeline/cli/commands.hpp"
#include "pipeline/grader/grade_command.hpp"

namespace pipette::cli {
namespace {

constexpr const char* kDescription =
    "grade shader submissions against an assignment; platform results, HTML report\n"
    "Grades shader submissions against an assignment file (docs/autograding.md): every test runs\n"
    "the student's shaders inside Pipette's interpreter under its limits, compares the picture,\n"
    "gives partial credit and explains what differs.\n"
    "  pipette grade ASSIGNMENT SUBMISSION_DIR [--format F] [--out FILE] [--report FILE]\n"
    "  pipette grade ASSIGNMENT --submissions DIR --out DIR [--jobs N] [--shard K/N]\n"
    "  pipette grade --merge DIR... [--out scores.csv]\n"
    "  pipette grade ASSIGNMENT --gradescope | --prairielearn | --classroom [--root DIR]\n";

struct Options {
  grader::GradeCommandOptions grade;
  std::vector<std::string> positional, merge;
  std::string jobsText;
  bool gradescope = false, prairielearn = false, classroom = false;
};

grader::GradeCommandOptions checkOptions(Options& o) {
  grader::GradeCommandOptions& g = o.grade;
  if (!o.jobsText.empty()) {
    std::optional<unsigned> n = parseCount(o.jobsText, 1, 256);
    if (!n) throw UsageError("--jobs takes a whole number from 1 to 256 (got '" + o.jobsText + "')");
    g.jobs = *n;
  }
  if (int(o.gradescope) + int(o.prairielearn) + int(o.classroom) > 1)
    throw UsageError("--gradescope, --prairielearn and --classroom are three layouts; give one");
  g.layout = o.gradescope      ? grader::PlatformLayout::Gradescope
             : o.prairielearn ? grader::PlatformLayout::PrairieLearn
             : o.classroom    ? grader::PlatformLayout::Classroom
                              : grader::PlatformLayout::None;
  if (!o.merge.empty()) {
    g.merge = o.merge;
    g.merge.insert(g.merge.end(), o.positional.begin(), o.positional.end());
    return g;
  }
  if (o.positional.empty()) throw UsageError("give the assignment (its file or folder) and a submission folder");
  if (o.positional.size() > 2) throw UsageError("too many arguments ('" + o.positional[2] + "')");
  g.assignment = o.positional[0];
  if (o.positional.size() == 2) g.submission = o.positional[1];
  return g;
}

}  // namespace

Command addGradeCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand("grade", kDescription);
  c->footer("Exit status: 0 every test passed (a platform layout or a batch: the results were written),\n"
            "1 not every test passed or the submission could not be graded, 2 the grader could not grade.");
  c->add_option("ARGS", o->positional, "the assignment, then the submission's folder")->type_name("");
  c->add_option("--format", o->grade.format, "text (default), json, gradescope, prairielearn, classroom")->type_name("F");
  c->add_option("-o,--out", o->grade.out, "where the result goes (default: standard output); a folder for a batch")->type_name("FILE");
  c->add_option("--report", o->grade.report, "also write an HTML report: expected, actual and difference images")->type_name("FILE");
  c->add_flag("--student", o->grade.student, "hide the details of tests that are not `visible` yet");
  c->add_option("--submissions", o->grade.submissionsDir, "grade every folder in DIR; writes <name>.result.json and scores.csv")
      ->type_name("DIR");
  c->add_option("-j,--jobs", o->jobsText, "submissions graded at once in a batch (default 1)")->type_name("N");
  c->add_option("--shard", o->grade.shard, "grade the K-th (from 0) of N parts of the batch, in name order")->type_name("K/N");
  c->add_option("--merge", o->merge, "join the result folders of the shards into one scores.csv")->type_name("DIR...");
  c->add_flag("--gradescope", o->gradescope, "read /autograder/submission, write /autograder/results/results.json");
  c->add_flag("--prairielearn", o->prairielearn, "read /grade/student, write /grade/results/results.json");
  c->add_flag("--classroom", o->classroom, "grade the current folder, append `result=BASE64` to $GITHUB_OUTPUT");
  c->add_option("--root", o->grade.root, "stands in for / in those layouts")->type_name("DIR");
  return {c, [o] { return grader::runGradeCommand(checkOptions(*o)); }};
}

}  // namespace pipette::cli
