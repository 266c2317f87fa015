// `pipette shader-test [options] FILE...`: runs piglit .shader_test files, several at once
// on worker threads (each file renders on one thread), prints a line per file that did not
// pass and a closing `N passed, N failed, N skipped`; exit 1 when anything failed.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "pipeline/cli/commands.hpp"
#include "pipeline/assets/image_io.hpp"
#include "pipeline/shader_test/expectations.hpp"
#include "pipeline/shader_test/shader_test_runner.hpp"

namespace pipette::cli {

namespace {

namespace st = pipette::shader_test;
namespace fs = std::filesystem;

constexpr const char* kUsage =
    "usage: pipette shader-test [options] FILE...\n"
    "\n"
    "Runs piglit .shader_test files (shader_runner's format and semantics) and reports each\n"
    "file's result: pass, fail (every failed probe with its line), skip (a [require] Pipette\n"
    "does not meet) or error (compile, link or runtime). Errors count as failures.\n"
    "  --jobs N           files run in parallel (default: all cores)\n"
    "  --list FILE        also run the paths listed in FILE, one a line (# comments)\n"
    "  --piglit-root DIR  resolve relative paths against DIR\n"
    "  --results FILE     write path<TAB>result<TAB>seconds<TAB>message per file (TSV)\n"
    "  --dump-dir DIR     write each file's final framebuffer to DIR as PNG\n"
    "  --expect FILE      compare with an expectations list (path<TAB>result<TAB>reason per\n"
    "                     expected non-pass); exit 1 only on unexpected results, passes too\n"
    "  --verbose          print every result and the compiler output of failures\n";

struct Options {
  std::vector<std::string> files;
  unsigned jobs = 0;
  std::string piglitRoot, results, dumpDir, expect;
  bool verbose = false, help = false;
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

bool parseOptions(const Args& args, Options& o) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= args.size()) return std::fprintf(stderr, "pipette shader-test: %s needs a value\n", a.c_str()), false;
      out = args[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") o.help = true;
    else if (a == "--verbose" || a == "-v") o.verbose = true;
    else if (a == "--jobs" || a == "-j") {
      if (!value(v)) return false;
      o.jobs = unsigned(std::max(1, std::atoi(v.c_str())));
    } else if (a == "--list") {
      if (!value(v)) return false;
      if (!readList(v, o.files)) return std::fprintf(stderr, "pipette shader-test: cannot read list '%s'\n", v.c_str()), false;
    } else if (a == "--piglit-root") {
      if (!value(o.piglitRoot)) return false;
    } else if (a == "--results") {
      if (!value(o.results)) return false;
    } else if (a == "--dump-dir") {
      if (!value(o.dumpDir)) return false;
    } else if (a == "--expect") {
      if (!value(o.expect)) return false;
    } else if (a.starts_with("-")) {
      return std::fprintf(stderr, "pipette shader-test: unknown option '%s'\n%s", a.c_str(), kUsage), false;
    } else {
      o.files.push_back(a);
    }
  }
  if (!o.help && o.files.empty()) return std::fprintf(stderr, "%s", kUsage), false;
  return true;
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

void dumpImage(const Options& o, size_t index, const std::string& path, const st::TestResult& r) {
  if (o.dumpDir.empty() || !r.framebuffer) return;
  std::string name = path;
  for (char& c : name)
    if (c == '/' || c == '\\') c = '_';
  if (name.ends_with(".shader_test")) name.resize(name.size() - 12);
  try {
    pipeline::writePng((fs::path(o.dumpDir) / (name + ".png")).string(), r.framebuffer->colorTarget(0));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pipette shader-test: %s\n", e.what());
  }
  (void)index;
}

void report(const Options& o, const std::string& shown, const st::TestResult& r) {
  if (r.status == st::TestStatus::Pass && !o.verbose) return;
  std::printf("%s: %s", st::statusName(r.status), shown.c_str());
  if (!r.message.empty()) std::printf(": %s", r.message.c_str());
  std::printf("\n");
  if (r.status == st::TestStatus::Fail || o.verbose)
    for (const std::string& f : r.failures) std::printf("    %s\n", f.c_str());
  if (o.verbose && !r.diagnostics.empty()) std::printf("%s", r.diagnostics.c_str());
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

}  // namespace

int runShaderTest(const Args& args) {
  Options o;
  if (!parseOptions(args, o)) return 2;
  if (o.help) return std::printf("%s", kUsage), 0;
  if (!o.dumpDir.empty()) fs::create_directories(o.dumpDir);
  unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = std::min<unsigned>(jobs, unsigned(o.files.size()));
  std::vector<st::TestResult> results(o.files.size());
  std::atomic<size_t> next{0};
  std::mutex printMutex;
  st::RunOptions runOptions;
  runOptions.keepFramebuffer = !o.dumpDir.empty();
  auto worker = [&]() {
    for (size_t i; (i = next++) < o.files.size();) {
      st::TestResult r = st::runShaderTestFile(resolve(o, o.files[i]), runOptions);
      dumpImage(o, i, o.files[i], r);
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
  size_t passed = 0, failed = 0, skipped = 0;
  for (const st::TestResult& r : results) {
    if (r.status == st::TestStatus::Pass) ++passed;
    else if (r.status == st::TestStatus::Skip) ++skipped;
    else ++failed;
  }
  if (!o.results.empty()) {
    std::ofstream out(o.results);
    if (!out) return std::fprintf(stderr, "pipette shader-test: cannot write '%s'\n", o.results.c_str()), 2;
    for (size_t i = 0; i < results.size(); ++i) {
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%.3f", results[i].seconds);
      out << o.files[i] << '\t' << st::statusName(results[i].status) << '\t' << seconds << '\t'
          << oneLine(results[i].message) << '\n';
    }
  }
  std::printf("%zu passed, %zu failed, %zu skipped\n", passed, failed, skipped);
  if (!o.expect.empty()) return checkExpectations(o, results);
  return failed ? 1 : 0;
}

}  // namespace pipette::cli
