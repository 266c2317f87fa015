// Batch grading: every submission folder under a folder, `jobs` at a time, each in a child
// process of its own (one broken submission, or a crash of the grader on it, never stops the
// batch), with the reference renders computed once beforehand and inherited by every child.
// Writes one result file per submission and a CSV of scores, the same bytes for any `jobs`;
// a shard K of N grades every N-th submission in name order, and mergeBatches joins shards.
#pragma once
#include <string>
#include <vector>

#include "pipeline/grader/assignment.hpp"
#include "pipeline/grader/output_formats.hpp"
#include "pipeline/grader/reference_images.hpp"

namespace pipette::grader {

struct BatchOptions {
  std::string outDir;  // results go here: <name>.result.json, <name>.<format file>, scores.csv
  OutputFormat format = OutputFormat::Json;
  OutputOptions output;
  unsigned jobs = 1;
  unsigned shardIndex = 0, shardCount = 1;  // grade those with index % count == shardIndex
  bool progress = false;                    // a progress bar on stderr
};

// The submission folders under `dir`, sorted by name (symbolic links and files are skipped).
std::vector<std::string> listSubmissions(const std::string& dir);
// The ones shard `index` of `count` grades.
std::vector<std::string> shardOf(const std::vector<std::string>& all, unsigned index, unsigned count);

struct BatchSummary {
  size_t graded = 0;
  size_t failedToGrade = 0;  // the grader itself failed (reported in that submission's result)
};

BatchSummary gradeBatch(const Assignment& assignment, const ReferenceImages& references, const std::vector<std::string>& submissions,
                        const BatchOptions& options);

// scores.csv of every <name>.result.json in `dirs` (a name in two folders is an error).
std::string mergeBatches(const std::vector<std::string>& dirs);

// The CSV for these results, sorted by submission: submission,score,max_score,gradable, then
// one column per test.
std::string scoresCsv(const std::vector<SubmissionResult>& results);

// Writes `bytes` to `path` through a temporary file and a rename, so that a failure never
// leaves half a file.
void writeFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace pipette::grader
