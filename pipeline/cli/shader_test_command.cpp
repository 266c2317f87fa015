// `pipette shader-test [options] FILE...`: runs piglit .shader_test files, several at once
// on worker threads (each file renders on one thread), prints a line per file that did not
// pass and a closing `N passed, N failed, N skipped`; exit 1 when anything failed, 2 on a bad
// command line.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "pipeline/assets/image_io.hpp"
#include "pipeline/cli/commands.hpp"
#include "pipeline/cli/output_file.hpp"
#include "pipeline/shader_test/expectations.hpp"
#include "pipeline/shader_test/shader_test_runner.hpp"

namespace pipette::cli {

namespace {

namespace st = pipette::shader_test;
namespace fs = std::filesystem;

constexpr const char* kDescription =
    "run piglit .shader_test files; pass/fail/skip per file\n"
    "Runs piglit .shader_test files (shader_runner's format and semantics) and reports each\n"
    "file's result: pass, fail (every failed probe with its line), skip (a [require] Pipette\n"
    "does not meet) or error (compile, link or runtime). Errors count as failures.\n";

struct Options {
  std::vector<std::string> files, lists;
  std::string jobsText, piglitRoot, results, dumpDir, expect;
  bool verbose = false, allowUnchecked = false, force = false;
  unsigned jobs = 0;
};

bool readList(const std::string& path, std::vector<std::string>& out) {
  std::ifstream in(path);
  if (!in) return false;
  for (std::string line; std::getline(in, line);) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
    size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    out.push_back(line.substr(start));
  }
  return true;
}

// --jobs, and the files of the --list files after the ones on the line.
void checkOptions(Options& o) {
  if (!o.jobsText.empty()) {
    std::optional<unsigned> n = parseCount(o.jobsText, 1, 256);
    if (!n) throw UsageError("--jobs takes a whole number from 1 to 256 (got '" + o.jobsText + "')");
    o.jobs = *n;
  }
  for (const std::string& list : o.lists)
    if (!readList(list, o.files)) throw UsageError("cannot read list '" + list + "'");
  if (o.files.empty()) throw UsageError("give .shader_test files, or --list FILE");
  if (!o.results.empty()) {
    std::vector<std::string> inputs = o.files, taken;
    inputs.insert(inputs.end(), o.lists.begin(), o.lists.end());
    inputs.push_back(o.expect);
    checkOutputPath(o.results, "--results", OutputKind::TextTable, inputs, taken, o.force);
  }
}

std::string resolve(const Options& o, const std::string& path) {
  if (o.piglitRoot.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(o.piglitRoot) / path).string();
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\t' || c == '\r') c = ' ';
  return s;
}

void dumpImage(const Options& o, const std::string& path, const st::TestResult& r) {
  if (o.dumpDir.empty() || !r.framebuffer) return;
  std::string name = path;
  for (char& c : name)
    if (c == '/' || c == '\\') c = '_';
  if (name.ends_with(".shader_test")) name.resize(name.size() - 12);
  try {
    writeReplacing((fs::path(o.dumpDir) / (name + ".png")).string(),
                   [&](const std::string& file) { pipeline::writePng(file, r.framebuffer->colorTarget(0)); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pipette shader-test: %s\n", e.what());
  }
}

void report(const Options& o, const std::string& shown, const st::TestResult& r) {
  if (r.status == st::TestStatus::Pass && !o.verbose && r.warnings.empty()) return;
  std::printf("%s: %s", st::statusName(r.status), shown.c_str());
  const bool listFailures = r.status == st::TestStatus::Fail || o.verbose;
  // The file is named once: a message that names it again ("t.shader_test:12: error: ...") keeps
  // only its line, and a failure listed below is not repeated on this line.
  std::string message = r.message;
  if (message.starts_with(r.path + ":")) {
    message = message.substr(r.path.size());
    if (size_t e = message.find(": error: "); e != std::string::npos) message.replace(e, 9, ": ");
  } else if (!message.empty()) {
    message = ": " + message;
  }
  if (listFailures && !r.failures.empty() && r.message.starts_with(r.failures.front())) message.clear();
  std::printf("%s\n", message.c_str());
  if (listFailures)
    for (const std::string& f : r.failures) std::printf("    %s\n", f.c_str());
  for (const std::string& w : r.warnings) std::printf("    warning: %s\n", w.c_str());
  if (o.verbose && !r.diagnostics.empty()) std::printf("%s", r.diagnostics.c_str());
}

// Every file on `jobs` threads, each result reported as it comes.
std::vector<st::TestResult> runFiles(const Options& o) {
  unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = std::min<unsigned>(jobs, unsigned(o.files.size()));
  std::vector<st::TestResult> results(o.files.size());
  std::atomic<size_t> next{0};
  std::mutex printMutex;
  st::RunOptions runOptions;
  runOptions.keepFramebuffer = !o.dumpDir.empty();
  runOptions.allowUnchecked = o.allowUnchecked;
  auto worker = [&]() {
    for (size_t i; (i = next++) < o.files.size();) {
      st::TestResult r = st::runShaderTestFile(resolve(o, o.files[i]), runOptions);
      dumpImage(o, o.files[i], r);
      r.framebuffer.reset();
      std::lock_guard<std::mutex> lock(printMutex);
      report(o, o.files[i], r);
      std::fflush(stdout);
      results[i] = std::move(r);
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 1; t < jobs; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  return results;
}

bool writeResults(const Options& o, const std::vector<st::TestResult>& results) {
  try {
    writeReplacing(o.results, [&](const std::string& file) {
      std::ofstream out(file);
      for (size_t i = 0; i < results.size(); ++i) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%.3f", results[i].seconds);
        out << o.files[i] << '\t' << st::statusName(results[i].status) << '\t' << seconds << '\t'
            << oneLine(results[i].message) << '\n';
      }
      if (!out.flush()) throw std::runtime_error(o.results + ": cannot write the file");
    });
  } catch (const std::runtime_error&) {
    return false;
  }
  return true;
}

int checkExpectations(const Options& o, const std::vector<st::TestResult>& results) {
  std::string error;
  std::optional<st::Expectations> e = st::readExpectations(o.expect, &error);
  if (!e) return std::fprintf(stderr, "pipette shader-test: %s\n", error.c_str()), 2;
  std::vector<std::string> unexpected = st::compareWithExpectations(*e, o.files, results);
  for (const std::string& u : unexpected) std::printf("%s\n", u.c_str());
  std::printf("%zu unexpected result(s) against %s\n", unexpected.size(), o.expect.c_str());
  return unexpected.empty() ? 0 : 1;
}

int runShaderTest(Options& o) {
  checkOptions(o);
  if (!o.dumpDir.empty()) fs::create_directories(o.dumpDir);
  std::vector<st::TestResult> results = runFiles(o);
  size_t passed = 0, failed = 0, skipped = 0;
  for (const st::TestResult& r : results) {
    if (r.status == st::TestStatus::Pass) ++passed;
    else if (r.status == st::TestStatus::Skip) ++skipped;
    else ++failed;
  }
  if (!o.results.empty() && !writeResults(o, results))
    return std::fprintf(stderr, "pipette shader-test: cannot write '%s'\n", o.results.c_str()), 2;
  std::printf("%zu passed, %zu failed, %zu skipped\n", passed, failed, skipped);
  if (!o.expect.empty()) return checkExpectations(o, results);
  return failed ? 1 : 0;
}

}  // namespace

Command addShaderTestCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand("shader-test", kDescription);
  c->footer("The last line is `N passed, N failed, N skipped`.\n"
            "Exit status: 0 when every file passed (with --expect: when every result was the expected\n"
            "one), 1 otherwise, 2 on a bad command line or an unreadable --list or --expect file.");
  c->add_option("FILE", o->files, "a .shader_test file")->type_name("");
  c->add_option("-j,--jobs", o->jobsText, "files run in parallel (default: all cores)")->type_name("N");
  c->add_option("--list", o->lists, "also run the paths listed in FILE, one a line (# comments)")
      ->type_name("FILE")
      ->allow_extra_args(false);
  c->add_option("--piglit-root", o->piglitRoot, "resolve relative paths against DIR")->type_name("DIR");
  c->add_option("--results", o->results, "write path<TAB>result<TAB>seconds<TAB>message per file (TSV)")
      ->type_name("FILE");
  c->add_option("--dump-dir", o->dumpDir, "write each file's final framebuffer to DIR as PNG")->type_name("DIR");
  c->add_option("--expect", o->expect,
                "compare with an expectations list (path<TAB>result<TAB>reason per\nexpected non-pass); exit 1 only on "
                "unexpected results, passes too")
      ->type_name("FILE");
  c->add_flag("--force", o->force, "let --results replace a file that is not a .tsv, .txt or .csv table");
  c->add_flag("-v,--verbose", o->verbose, "print every result and the compiler output of failures");
  c->add_flag("--allow-unchecked", o->allowUnchecked,
              "piglit's leniency, each with a warning: pass a file whose [test] checks\nnothing (no probe, no link "
              "success/error), and take a uniform line with\ntoo few or too many values (default: both are errors)");
  return {c, [o] { return runShaderTest(*o); }};
}

}  // namespace pipette::cli
