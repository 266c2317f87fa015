// The batch loop: fork a child per submission while fewer than `jobs` run, reap them in any
// order, and build the CSV from the result files afterwards in name order, so the output does
// not depend on which child finished first.
#include "pipeline/grader/batch_grader.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

#include "pipeline/grader/submission_grader.hpp"
#include "pipeline/grader/text_format.hpp"

namespace pipette::grader {
namespace {

namespace fs = std::filesystem;

const char* extensionOf(OutputFormat f) {
  switch (f) {
    case OutputFormat::Text: return ".txt";
    case OutputFormat::Json: return "";
    case OutputFormat::Gradescope: return ".gradescope.json";
    case OutputFormat::PrairieLearn: return ".prairielearn.json";
    case OutputFormat::Classroom: return ".classroom.json";
  }
  return "";
}

std::string resultPath(const BatchOptions& o, const std::string& name) { return (fs::path(o.outDir) / (name + ".result.json")).string(); }

void writeResults(const SubmissionResult& r, const BatchOptions& o) {
  writeFileAtomically(resultPath(o, r.submission), toJson(r).dump(2) + "\n");
  if (o.format != OutputFormat::Json)
    writeFileAtomically((fs::path(o.outDir) / (r.submission + extensionOf(o.format))).string(), formatResult(r, o.format, o.output));
}

// What the CSV and the result file say when the grader itself failed on a submission.
SubmissionResult failedResult(const Assignment& a, const std::string& dir, const std::string& why) {
  SubmissionResult r;
  r.assignment = a.name, r.submission = fs::path(dir).filename().string(), r.gradable = false;
  r.formatErrors.push_back("the grader failed on this submission (" + why + "); please tell the instructor");
  for (const TestSpec& t : a.tests) {
    TestOutcome o;
    o.name = t.name, o.maxScore = t.points, o.status = TestStatus::NotRun, o.summary = "not run";
    r.tests.push_back(o);
  }
  r.maxScore = a.maxScore();
  return r;
}

void drawProgress(size_t done, size_t total) {
  const int width = 40;
  int filled = total ? int(width * done / total) : width;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu submissions", std::string(size_t(filled), '#').c_str(),
               std::string(size_t(width - filled), ' ').c_str(), done, total);
  if (done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

SubmissionResult readResult(const std::string& path) {
  std::ifstream in(path);
  try {
    return fromJson(nlohmann::json::parse(in));
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not a result file of `pipette grade` (" + e.what() + ")");
  }
}

}  // namespace

std::vector<std::string> listSubmissions(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (!e.is_symlink() && e.is_directory()) out.push_back(e.path().string());
  if (ec) throw std::runtime_error(dir + ": cannot list the submissions (" + ec.message() + ")");
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> shardOf(const std::vector<std::string>& all, unsigned index, unsigned count) {
  std::vector<std::string> out;
  for (size_t i = 0; i < all.size(); ++i)
    if (i % count == index) out.push_back(all[i]);
  return out;
}

BatchSummary gradeBatch(const Assignment& a, const ReferenceImages& refs, const std::vector<std::string>& submissions,
                        const BatchOptions& o) {
  fs::create_directories(o.outDir);
  BatchSummary summary;
  std::map<pid_t, std::string> running;
  size_t next = 0, done = 0;
  if (o.progress) drawProgress(0, submissions.size());
  while (done < submissions.size()) {
    while (next < submissions.size() && running.size() < std::max(1u, o.jobs)) {
      std::fflush(nullptr);
      pid_t pid = fork();
      if (pid == 0) {
        int code = 0;
        try {
          writeResults(gradeSubmission(a, refs, submissions[next]), o);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "%s: %s\n", submissions[next].c_str(), e.what());
          code = 3;
        }
        _exit(code);
      }
      if (pid < 0) throw std::runtime_error("cannot start a grading process (fork failed)");
      running[pid] = submissions[next++];
    }
    int status = 0;
    pid_t pid = wait(&status);
    if (pid < 0) continue;
    std::string dir = running[pid];
    running.erase(pid);
    ++done;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) ++summary.graded;
    else {
      ++summary.failedToGrade;
      std::string why = WIFSIGNALED(status) ? std::string("signal ") + strsignal(WTERMSIG(status)) : "exit " + std::to_string(WEXITSTATUS(status));
      writeResults(failedResult(a, dir, why), o);
    }
    if (o.progress) drawProgress(done, submissions.size());
  }
  std::vector<SubmissionResult> results;
  for (const std::string& dir : submissions) results.push_back(readResult(resultPath(o, fs::path(dir).filename().string())));
  writeFileAtomically((fs::path(o.outDir) / "scores.csv").string(), scoresCsv(results));
  return summary;
}

std::string scoresCsv(const std::vector<SubmissionResult>& unsorted) {
  std::vector<const SubmissionResult*> results;
  for (const SubmissionResult& r : unsorted) results.push_back(&r);
  std::sort(results.begin(), results.end(), [](auto* x, auto* y) { return x->submission < y->submission; });
  std::string csv = "submission,score,max_score,gradable";
  if (!results.empty())
    for (const TestOutcome& t : results[0]->tests) csv += "," + csvField(t.name);
  csv += "\n";
  for (const SubmissionResult* r : results) {
    csv += csvField(r->submission) + "," + formatNumber(r->score) + "," + formatNumber(r->maxScore) + "," + (r->gradable ? "yes" : "no");
    for (const TestOutcome& t : r->tests) csv += "," + formatNumber(t.score);
    csv += "\n";
  }
  return csv;
}

std::string mergeBatches(const std::vector<std::string>& dirs) {
  std::vector<SubmissionResult> results;
  std::set<std::string> seen;
  for (const std::string& dir : dirs) {
    std::error_code ec;
    std::vector<std::string> files;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
      if (e.is_regular_file() && e.path().filename().string().ends_with(".result.json")) files.push_back(e.path().string());
    if (ec) throw std::runtime_error(dir + ": cannot read the shard's results (" + ec.message() + ")");
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) {
      results.push_back(readResult(f));
      if (!seen.insert(results.back().submission).second)
        throw std::runtime_error(f + ": submission '" + results.back().submission + "' is in two shards");
    }
  }
  return scoresCsv(results);
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  std::string temp = path + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out.flush()) {
      std::error_code ec;
      fs::remove(temp, ec);
      throw std::runtime_error(path + ": cannot write the file");
    }
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot write the file (" + ec.message() + ")");
}

}  // namespace pipette::grader
