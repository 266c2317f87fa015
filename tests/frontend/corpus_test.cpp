// The accept/reject corpus (tests/frontend/corpus/<dialect>/, format in its README.md): every case
// is compiled by the frontend (a vertex + fragment pair is also linked by linkStages) and by Mesa
// through mesa_compile, and the verdicts must agree with each other and with the case's own
// `// expect:` line. A case marked `// mesa-differs:` says why Pipette follows another reading;
// for it, Mesa must still disagree, so that the note stays true.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>

#include "frontend/stage_linker.hpp"
#include "tests/frontend/helpers/test_util.hpp"
#include "tests/helpers/run_command.hpp"

namespace pipette::frontend::test {

namespace {

namespace fs = std::filesystem;

const std::string kCorpus = std::string(PIPETTE_SOURCE_DIR) + "/tests/frontend/corpus";

struct Located {
  std::string file;  // path relative to the corpus
  int line = 0;
  bool operator<(const Located& o) const { return std::tie(file, line) < std::tie(o.file, o.line); }
  bool operator==(const Located& o) const = default;
};

struct CorpusCase {
  std::string dialect;             // the folder: "110", "330core", "es100", ...
  std::vector<std::string> files;  // relative to the corpus, vertex shader first
  bool accept = false;
  Located firstError;              // for a reject: where the first error must be
  std::set<Located> warnings;      // for an accept: every warning Pipette must give, and no other
  bool mesaDiffers = false;
  bool hasExpectation = false;

  std::string name() const {
    std::string n = files[0];
    for (size_t i = 1; i < files.size(); ++i) n += "+" + files[i];
    return n;
  }
  std::string spec() const {  // mesa_compile's argument
    std::string s;
    for (const std::string& f : files) s += (s.empty() ? "" : "+") + kCorpus + "/" + f;
    return s;
  }
};

void readExpectations(const std::string& file, CorpusCase& c) {
  static const std::regex kExpect(R"(^\s*//\s*expect:\s*(accept|reject)(?:\s+(\d+))?\s*$)");
  static const std::regex kWarning(R"(^\s*//\s*warning:\s*(\d+)\s*$)");
  static const std::regex kDiffers(R"(^\s*//\s*mesa-differs:)");
  std::istringstream lines(readSourceFile("tests/frontend/corpus/" + file));
  std::smatch m;
  for (std::string line; std::getline(lines, line);) {
    if (std::regex_match(line, m, kExpect)) {
      c.hasExpectation = true;
      c.accept = m[1] == "accept";
      if (!c.accept) c.firstError = {file, m[2].matched ? std::stoi(m[2]) : 0};
    }
    if (std::regex_match(line, m, kWarning)) c.warnings.insert({file, std::stoi(m[1])});
    if (std::regex_search(line, kDiffers)) c.mesaDiffers = true;
  }
}

// Every .vert and .frag of every dialect folder; `name.vert` and `name.frag` side by side are one case.
std::vector<CorpusCase> loadCorpus() {
  std::vector<CorpusCase> cases;
  std::vector<fs::path> dirs;
  for (const fs::directory_entry& d : fs::directory_iterator(kCorpus))
    if (d.is_directory()) dirs.push_back(d.path());
  std::sort(dirs.begin(), dirs.end());
  for (const fs::path& dir : dirs) {
    std::set<std::string> stems;
    for (const fs::directory_entry& f : fs::directory_iterator(dir))
      if (f.path().extension() == ".vert" || f.path().extension() == ".frag") stems.insert(f.path().stem().string());
    for (const std::string& stem : stems) {
      CorpusCase c;
      c.dialect = dir.filename().string();
      for (const char* ext : {".vert", ".frag"})
        if (fs::exists(dir / (stem + ext))) c.files.push_back(c.dialect + "/" + stem + ext);
      for (const std::string& f : c.files) readExpectations(f, c);
      cases.push_back(c);
    }
  }
  return cases;
}

struct Verdict {
  bool accept = false;
  Located firstError;
  std::set<Located> warnings;
  std::string log;
};

Verdict compileWithPipette(const CorpusCase& c) {
  Verdict v;
  std::vector<CompiledShader> shaders;
  std::vector<Diagnostic> all;
  for (const std::string& f : c.files) {
    ShaderStage stage = f.ends_with(".vert") ? ShaderStage::Vertex : ShaderStage::Fragment;
    shaders.push_back(compileShader({f, readSourceFile("tests/frontend/corpus/" + f), stage}));
    all.insert(all.end(), shaders.back().diagnostics.begin(), shaders.back().diagnostics.end());
  }
  bool compiled = std::all_of(shaders.begin(), shaders.end(), [](const CompiledShader& s) { return s.ok; });
  v.accept = compiled;
  if (compiled && shaders.size() == 2) {
    LinkResult link = linkStages(shaders[0], shaders[1]);
    all.insert(all.end(), link.diagnostics.begin(), link.diagnostics.end());
    v.accept = link.ok;
  }
  for (const Diagnostic& d : all) {
    if (d.severity == Severity::Error && v.firstError.file.empty()) v.firstError = {d.file, d.line};
    if (d.severity == Severity::Warning) v.warnings.insert({d.file, d.line});
  }
  v.log = formatDiagnostics(all);
  return v;
}

// mesa_compile over every case at once (one process, one context per kind): spec -> accepted, log.
std::map<std::string, std::pair<bool, std::string>> compileWithMesa(const std::vector<CorpusCase>& cases, std::string& error) {
  std::string command = std::string(PIPETTE_MESA_COMPILE);
  for (const CorpusCase& c : cases) command += " '" + c.spec() + "'";
  pipette::test::CommandRun run = pipette::test::runCommand(command + " 2>&1");
  std::map<std::string, std::pair<bool, std::string>> out;
  if (run.status != 0) error = run.out;
  std::istringstream lines(run.out);
  std::string current;
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("case ")) current = line.substr(5);
    if (!current.empty()) out[current].second += line + "\n";
    if (line.starts_with("verdict: ")) out[current].first = line == "verdict: accept";
  }
  return out;
}

std::string describe(const Located& l) { return l.file + ":" + std::to_string(l.line); }

}  // namespace

TEST(Corpus, EveryDialectHasAcceptAndRejectCases) {
  std::map<std::string, std::pair<int, int>> counts;  // dialect -> (accepts, rejects)
  for (const CorpusCase& c : loadCorpus()) {
    EXPECT_TRUE(c.hasExpectation) << c.name() << " has no `// expect:` line";
    EXPECT_TRUE(c.accept || c.firstError.line > 0) << c.name() << ": a reject names the line of its first error";
    (c.accept ? counts[c.dialect].first : counts[c.dialect].second)++;
  }
  for (const char* dialect : {"110", "120", "130", "150", "330core", "330compat", "4xx", "es100", "es300"}) {
    EXPECT_GE(counts[dialect].first, 3) << dialect;
    EXPECT_GE(counts[dialect].second, 3) << dialect;
  }
}

TEST(Corpus, PipetteGivesEachCaseItsExpectedVerdictLineAndWarnings) {
  for (const CorpusCase& c : loadCorpus()) {
    Verdict v = compileWithPipette(c);
    EXPECT_EQ(v.accept, c.accept) << c.name() << "\n" << v.log;
    if (!c.accept && !v.accept) {
      EXPECT_EQ(describe(v.firstError), describe(c.firstError)) << c.name() << "\n" << v.log;
    }
    if (c.accept && v.accept) {
      EXPECT_TRUE(v.warnings == c.warnings) << c.name() << ": warnings differ\n" << v.log;
    }
  }
}

TEST(Corpus, PipetteAgreesWithMesa) {
  ASSERT_NE(std::string(PIPETTE_MESA_COMPILE), "") << "mesa_compile was not built: Mesa's EGL is missing (run scripts/setup.sh)";
  std::vector<CorpusCase> cases = loadCorpus();
  std::string error;
  std::map<std::string, std::pair<bool, std::string>> mesa = compileWithMesa(cases, error);
  ASSERT_EQ(error, "") << "mesa_compile failed";
  std::map<std::string, std::pair<int, int>> agreement;  // dialect -> (agree, cases)
  int differs = 0;
  for (const CorpusCase& c : cases) {
    auto m = mesa.find(c.spec());
    ASSERT_NE(m, mesa.end()) << c.name() << " missing from mesa_compile's output";
    bool mesaAccepts = m->second.first;
    bool pipetteAccepts = compileWithPipette(c).accept;
    agreement[c.dialect].second++;
    if (mesaAccepts == pipetteAccepts) agreement[c.dialect].first++;
    if (c.mesaDiffers) {
      ++differs;
      EXPECT_NE(mesaAccepts, pipetteAccepts) << c.name() << " is marked mesa-differs, but Mesa agrees now: drop the mark\n"
                                            << m->second.second;
    } else {
      EXPECT_EQ(mesaAccepts, pipetteAccepts) << c.name() << ": Pipette " << (pipetteAccepts ? "accepts" : "rejects")
                                             << ", Mesa " << (mesaAccepts ? "accepts" : "rejects") << "\n"
                                             << m->second.second;
    }
  }
  std::string summary = "corpus agreement with Mesa (agree/cases):";
  int agree = 0, total = 0;
  for (const auto& [dialect, n] : agreement) {
    summary += " " + dialect + " " + std::to_string(n.first) + "/" + std::to_string(n.second) + ";";
    agree += n.first, total += n.second;
  }
  summary += " all " + std::to_string(agree) + "/" + std::to_string(total) + ", " + std::to_string(differs) +
             " marked mesa-differs";
  RecordProperty("summary", summary);
  std::printf("%s\n", summary.c_str());
}

}  // namespace pipette::frontend::test
