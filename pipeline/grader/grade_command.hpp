// `pipette grade`, independent of how its arguments are parsed: one submission (to a file or
// stdout, with an optional HTML report), a batch (--submissions), a merge of shards, or a
// platform's layout (--gradescope, --prairielearn, --classroom) under a root folder.
#pragma once
#include <string>
#include <vector>

#include "pipeline/grader/output_formats.hpp"

namespace pipette::grader {

enum class PlatformLayout { None, Gradescope, PrairieLearn, Classroom };

struct GradeCommandOptions {
  std::string assignment;         // the assignment file, or its folder
  std::string submission;         // one submission's folder
  std::string submissionsDir;     // a folder of submission folders (batch)
  std::vector<std::string> merge; // shard result folders to join
  std::string format = "text";
  std::string out;                // file (one submission, merge) or folder (batch); empty: stdout
  std::string report;             // the HTML report (one submission)
  bool student = false;           // hide what is not `visible`
  unsigned jobs = 1;
  std::string shard;              // "K/N", K from 0
  PlatformLayout layout = PlatformLayout::None;
  std::string root = "/";         // stands in for / in the platform layouts
};

// Exit status: 0 graded and every test passed (layouts and batches: results written), 1 graded
// with failures or not gradable, 2 the grader could not grade (usage, assignment, reference).
int runGradeCommand(GradeCommandOptions options);

}  // namespace pipette::grader
