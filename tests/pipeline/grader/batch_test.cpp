// Batches, shards, platform layouts and limits, through the grade command itself: the same
// bytes for any --jobs, shards merged equal to the unsharded CSV, a broken or hostile
// submission graded without stopping the batch, the Gradescope / PrairieLearn / Classroom
// layouts under --root, and tests stopped by their wall-time and memory limits.
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "pipeline/grader/grade_command.hpp"
#include "tests/pipeline/grader/platform_schema.hpp"

namespace pipette::grader {
namespace {

namespace fs = std::filesystem;

const fs::path kAssignment = fs::path(PIPETTE_SOURCE_DIR) / "shaders/assignments/blinn-phong";

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file in `dir` by name -> contents.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out[e.path().filename().string()] = readFile(e.path());
  return out;
}

class BatchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("pipette-batch-test-" + std::to_string(::getpid()));
    fs::create_directories(root_ / "subs");
    for (const auto& e : fs::directory_iterator(kAssignment / "submissions")) fs::copy(e.path(), root_ / "subs" / e.path().filename(), fs::copy_options::recursive);
    fs::create_directories(root_ / "subs/symlinked-file");  // hostile: a link to a secret
    fs::copy(kAssignment / "reference/phong.vert", root_ / "subs/symlinked-file/phong.vert");
    fs::create_symlink("/etc/passwd", root_ / "subs/symlinked-file/phong.frag");
    fs::create_directories(root_ / "subs/missing-file");
    fs::copy(kAssignment / "reference/phong.vert", root_ / "subs/missing-file/phong.vert");
    fs::create_directory_symlink(kAssignment / "submissions/right", root_ / "subs/linked-folder");  // skipped
  }
  void TearDown() override { fs::remove_all(root_); }

  int grade(GradeCommandOptions o) { return runGradeCommand(std::move(o)); }
  GradeCommandOptions batch(const std::string& out, unsigned jobs, const std::string& shard = "") {
    GradeCommandOptions o;
    o.assignment = kAssignment.string(), o.submissionsDir = (root_ / "subs").string(), o.out = (root_ / out).string();
    o.jobs = jobs, o.shard = shard, o.format = "gradescope";
    return o;
  }
  fs::path root_;
};

TEST_F(BatchTest, SameBytesForAnyJobsAndShardsMergeToTheSameScores) {
  ASSERT_EQ(grade(batch("one", 1)), 0);
  ASSERT_EQ(grade(batch("three", 3)), 0);
  std::map<std::string, std::string> one = snapshot(root_ / "one"), three = snapshot(root_ / "three");
  EXPECT_EQ(one, three);
  EXPECT_EQ(one.size(), 8u * 2 + 1);  // 8 submissions (the linked folder is skipped), 2 files each, scores.csv
  std::string csv = one["scores.csv"];
  EXPECT_NE(csv.find("\nright,11,11,yes,1,3,4,1,2\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nsymlinked-file,0,11,no,"), std::string::npos);
  EXPECT_NE(csv.find("\nmissing-file,0,11,no,"), std::string::npos);
  EXPECT_EQ(csv.find("linked-folder"), std::string::npos);
  EXPECT_NE(one["symlinked-file.result.json"].find("phong.frag: is a symbolic link"), std::string::npos);
  EXPECT_EQ(one["symlinked-file.result.json"].find("root:"), std::string::npos);  // nothing of /etc/passwd

  ASSERT_EQ(grade(batch("shard0", 2, "0/2")), 0);
  ASSERT_EQ(grade(batch("shard1", 1, "1/2")), 0);
  EXPECT_EQ(snapshot(root_ / "shard0").size() + snapshot(root_ / "shard1").size(), one.size() + 1);
  GradeCommandOptions merge;
  merge.merge = {(root_ / "shard0").string(), (root_ / "shard1").string()};
  merge.out = (root_ / "merged.csv").string();
  ASSERT_EQ(grade(merge), 0);
  EXPECT_EQ(readFile(root_ / "merged.csv"), csv);
  for (const auto& [name, bytes] : snapshot(root_ / "shard1"))
    if (name != "scores.csv") {
      EXPECT_EQ(bytes, one[name]) << name;
    }
}

TEST_F(BatchTest, BadShardsAndMergesAreRefused) {
  EXPECT_EQ(grade(batch("x", 1, "2/2")), 2);
  EXPECT_EQ(grade(batch("x", 1, "1-2")), 2);
  GradeCommandOptions merge;
  merge.merge = {(root_ / "subs").string()};  // no result files: an empty merge is fine...
  merge.out = (root_ / "m.csv").string();
  EXPECT_EQ(grade(merge), 0);
  ASSERT_EQ(grade(batch("a", 1, "0/4")), 0);
  merge.merge = {(root_ / "a").string(), (root_ / "a").string()};  // ...the same submission twice is not
  EXPECT_EQ(grade(merge), 2);
}

// Grades the sample `sample` in `layout` under a fresh root, with the submission where the
// platform puts it (`submissionAt`), and returns the results file the platform reads.
nlohmann::json gradeInLayout(const fs::path& root, PlatformLayout layout, const std::string& sample, const std::string& submissionAt,
                             const std::string& resultsAt) {
  fs::create_directories((root / submissionAt).parent_path());
  fs::copy(kAssignment / "submissions" / sample, root / submissionAt, fs::copy_options::recursive);
  GradeCommandOptions o;
  o.assignment = kAssignment.string(), o.layout = layout, o.root = root.string();
  EXPECT_EQ(runGradeCommand(o), 0);
  return nlohmann::json::parse(readFile(root / resultsAt));
}

TEST_F(BatchTest, ResultsNeverReplaceAnInput) {
  fs::path sub = root_ / "subs/right";
  std::string before = readFile(sub / "phong.frag");
  GradeCommandOptions o;
  o.assignment = kAssignment.string(), o.submission = sub.string(), o.out = (sub / "phong.frag").string();
  EXPECT_EQ(grade(o), 2);
  o.out = (root_ / "fine.txt").string(), o.report = (sub / "phong.vert").string();
  EXPECT_EQ(grade(o), 2);
  EXPECT_EQ(readFile(sub / "phong.frag"), before);
  o.report = (root_ / "report.html").string();
  EXPECT_EQ(grade(o), 0);
  EXPECT_TRUE(fs::exists(root_ / "report.html"));
}

TEST_F(BatchTest, GradescopeLayoutUnderARoot) {
  nlohmann::json j = gradeInLayout(root_ / "gs", PlatformLayout::Gradescope, "wrong-half-vector", "autograder/submission",
                                   "autograder/results/results.json");
  EXPECT_EQ(test::checkGradescope(j), test::Problems{});
  EXPECT_NEAR(j["score"].get<double>(), 5.697, 1e-9);
  EXPECT_EQ(j["tests"].size(), 5u);
}

TEST_F(BatchTest, PrairieLearnLayoutMarksACompileErrorNotGradable) {
  nlohmann::json j = gradeInLayout(root_ / "pl", PlatformLayout::PrairieLearn, "does-not-compile", "grade/student",
                                   "grade/results/results.json");
  EXPECT_EQ(test::checkPrairieLearn(j), test::Problems{});
  EXPECT_FALSE(j["gradable"].get<bool>());
  EXPECT_NE(j["format_errors"][0].get<std::string>().find("phong.frag:20:47: error: missing ';'"), std::string::npos);
}

TEST_F(BatchTest, ClassroomLayoutAppendsABase64ResultToTheStepOutputs) {
  fs::path out = root_ / "github_output";
  std::ofstream(out) << "earlier=1\n";
  GradeCommandOptions o;
  o.assignment = kAssignment.string(), o.layout = PlatformLayout::Classroom;
  o.submission = (kAssignment / "submissions/right").string(), o.out = out.string();
  ASSERT_EQ(grade(o), 0);
  std::string text = readFile(out);
  ASSERT_EQ(text.rfind("earlier=1\nresult=", 0), 0u) << text;
  std::string b64 = text.substr(text.find("result=") + 7);
  b64.pop_back();  // the newline
  // Decode base64 (standard alphabet) and check the JSON inside.
  std::string json;
  int bits = 0, value = 0;
  for (char c : b64) {
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* p = std::strchr(alphabet, c);
    if (c == '=' || !p) break;
    value = value << 6 | int(p - alphabet), bits += 6;
    if (bits >= 8) json += char(value >> (bits - 8) & 0xff), bits -= 8;
  }
  nlohmann::json j = nlohmann::json::parse(json);
  EXPECT_EQ(test::checkClassroom(j), test::Problems{});
  EXPECT_EQ(j["status"], "pass");
  EXPECT_DOUBLE_EQ(j["max_score"].get<double>(), 11.0);
}

// An assignment of one scene test whose limits a shader runs into.
class LimitsTest : public BatchTest {
 protected:
  fs::path assignmentWith(const std::string& limits, const std::string& size, const std::string& frag) {
    fs::path a = root_ / "limits";
    fs::create_directories(a / "student");
    std::ofstream(a / "scene.toml") << "[output]\nsize = " << size << "\n[[objects]]\nmesh = \"fullscreen\"\nfragment = \"f.frag\"\n";
    std::ofstream(a / "assignment.toml") << "[assignment]\nfiles = [\"f.frag\"]\n[[tests]]\nname = \"t\"\npoints = 1\n"
                                            "scene = \"scene.toml\"\n[[tests.probes]]\nat = [0, 0]\ncolor = [1, 1, 1]\n"
                                            "[tests.limits]\n" << limits << "\n";
    std::ofstream(a / "student/f.frag") << frag;
    return a;
  }
  std::string gradeText(const fs::path& a) {
    GradeCommandOptions o;
    o.assignment = a.string(), o.submission = (a / "student").string(), o.out = (root_ / "out.txt").string();
    EXPECT_EQ(grade(o), 1);
    return readFile(root_ / "out.txt");
  }
};

TEST_F(LimitsTest, ASlowShaderIsStoppedAtTheWallTime) {
  std::string slow = "#version 330 core\nout vec4 c;\nvoid main() {\n  float x = 0.0;\n"
                     "  for (int i = 0; i < 30000; ++i) x += sin(x + float(i));\n  c = vec4(x);\n}\n";
  auto start = std::chrono::steady_clock::now();
  std::string text = gradeText(assignmentWith("seconds = 0.5", "[128, 128]", slow));
  EXPECT_NE(text.find("[ERROR] t  (0 / 1)"), std::string::npos) << text;
  EXPECT_NE(text.find("the test was stopped: it ran longer than the wall-time limit of 0.5 s"), std::string::npos) << text;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

TEST_F(LimitsTest, AHugeFramebufferIsStoppedAtTheMemoryLimit) {
  std::string white = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  std::string text = gradeText(assignmentWith("memory_mb = 64", "[8192, 8192]", white));
  EXPECT_NE(text.find("needed more memory than the limit of 64 MB"), std::string::npos) << text;
}

}  // namespace
}  // namespace pipette::grader
