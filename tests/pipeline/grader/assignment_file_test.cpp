// The assignment file reader: a complete file read back field by field, and each kind of
// mistake an instructor makes reported at its line and column.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "pipeline/grader/assignment_file.hpp"
#include "pipeline/grader/reference_images.hpp"

namespace pipette::grader {
namespace {

namespace fs = std::filesystem;

// A folder with a scene, a PNG-named file and a reference folder, so paths resolve.
class AssignmentFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pipette-assignment-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "reference");
    std::ofstream(dir_ / "scene.toml") << "[[objects]]\nvertex = \"a.vert\"\nfragment = \"a.frag\"\n";
    std::ofstream(dir_ / "expected.png") << "not read by the parser";
  }
  void TearDown() override { fs::remove_all(dir_); }
  Assignment parse(const std::string& text) { return parseAssignment(text, (dir_ / "assignment.toml").string()); }
  // The error message, or "" when the text parses.
  std::string error(const std::string& text) {
    try {
      parse(text);
    } catch (const AssignmentError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

const char* kHeader = "[assignment]\nname = \"A\"\nfiles = [\"a.vert\", \"a.frag\"]\nreference = \"reference\"\n";

TEST_F(AssignmentFileTest, ReadsEveryField) {
  Assignment a = parse(std::string(kHeader) +
                       "[limits]\ninstructions = 5000\nseconds = 3\nmemory_mb = 256\n"
                       "[[tests]]\nname = \"compiles\"\npoints = 1\ncompile = \"scene.toml\"\n"
                       "[[tests]]\nname = \"looks\"\npoints = 2.5\nscene = \"scene.toml\"\ncompare = \"ssim\"\n"
                       "full_credit = 0.98\nno_credit = 0.8\ndepends_on = [\"compiles\"]\nvisibility = \"hidden\"\n"
                       "tags = [\"x\"]\n[tests.limits]\nseconds = 1.5\n"
                       "[[tests]]\nname = \"png\"\npoints = 1\nscene = \"scene.toml\"\nexpected = \"expected.png\"\n"
                       "compare = \"flip\"\nppd = 40\n"
                       "[[tests]]\nname = \"probe\"\npoints = 1\nscene = \"scene.toml\"\n"
                       "[[tests.probes]]\nat = [3, 4]\ncolor = [1, 0, 0]\ntolerance = 0.1\n");
  EXPECT_EQ(a.name, "A");
  EXPECT_EQ(a.files, (std::vector<std::string>{"a.vert", "a.frag"}));
  EXPECT_EQ(a.limits.instructions, 5000u);
  ASSERT_EQ(a.tests.size(), 4u);
  EXPECT_EQ(a.tests[0].compare.metric, MetricKind::Compile);
  const TestSpec& looks = a.tests[1];
  EXPECT_EQ(looks.compare.metric, MetricKind::Ssim);
  EXPECT_DOUBLE_EQ(looks.points, 2.5);
  EXPECT_DOUBLE_EQ(looks.compare.fullCredit, 0.98);
  EXPECT_DOUBLE_EQ(looks.compare.noCredit, 0.8);
  EXPECT_EQ(looks.dependsOn, std::vector<std::string>{"compiles"});
  EXPECT_EQ(looks.visibility, Visibility::Hidden);
  EXPECT_DOUBLE_EQ(looks.limits.seconds, 1.5);
  EXPECT_EQ(looks.limits.instructions, 5000u);  // inherited from [limits]
  EXPECT_TRUE(looks.comparesWithReference());
  EXPECT_EQ(a.tests[2].compare.metric, MetricKind::Flip);
  EXPECT_FLOAT_EQ(a.tests[2].compare.pixelsPerDegree, 40.0f);
  EXPECT_FALSE(a.tests[2].comparesWithReference());
  ASSERT_EQ(a.tests[3].probes.size(), 1u);
  EXPECT_EQ(a.tests[3].compare.metric, MetricKind::Probes);
  EXPECT_EQ(a.tests[3].probes[0].x, 3u);
  EXPECT_DOUBLE_EQ(a.maxScore(), 5.5);
}

TEST_F(AssignmentFileTest, MistakesNameTheLineAndColumn) {
  std::string base = std::string(kHeader) + "[[tests]]\nname = \"t\"\npoints = 1\n";  // tests start at line 5
  EXPECT_NE(error(base + "scene = \"scene.toml\"\npoint = 2\n").find("assignment.toml:9:1: error: unknown key 'point' in [[tests]]"),
            std::string::npos);
  EXPECT_NE(error(base + "scene = \"nope.toml\"\n").find(":8:9: error: scene 'nope.toml' is not a file"), std::string::npos);
  EXPECT_NE(error(base + "scene = \"scene.toml\"\nvisibility = \"secret\"\n").find(":9:14: error: visibility 'secret' is not one of"),
            std::string::npos);
  EXPECT_NE(error(base + "scene = \"scene.toml\"\ndepends_on = [\"later\"]\n").find("which is not a test above this one"),
            std::string::npos);
  EXPECT_NE(error(base + "scene = \"scene.toml\"\ncompare = \"ssim\"\nfull_credit = 0.9\nno_credit = 0.95\n").find("no_credit must be below"),
            std::string::npos);
  EXPECT_NE(error(base + "compile = \"scene.toml\"\nscene = \"scene.toml\"\n").find("exactly one of"), std::string::npos);
  EXPECT_NE(error(base + "scene = \"scene.toml\"\n[tests.limits]\nseconds = 100000\n").find("seconds must be from 0.1 to 600"),
            std::string::npos);
  EXPECT_NE(error("[assignment]\nfiles = [\"../x.frag\"]\n").find("plain names"), std::string::npos);
  EXPECT_NE(error("[assignment]\nfiles = [\"a.frag\"]\n").find("no tests"), std::string::npos);
  EXPECT_NE(error("[assignment\n").find("assignment.toml:1:"), std::string::npos);
  std::string dup = base + "compile = \"scene.toml\"\n[[tests]]\nname = \"t\"\npoints = 1\ncompile = \"scene.toml\"\n";
  EXPECT_NE(error(dup).find(":10:8: error: there is already a test named 't'"), std::string::npos);
}

TEST_F(AssignmentFileTest, SceneTestsWithoutAReferenceNeedSomethingToCompareWith) {
  std::string text = "[assignment]\nfiles = [\"a.frag\"]\n[[tests]]\nname = \"t\"\npoints = 1\nscene = \"scene.toml\"\n";
  EXPECT_NE(error(text).find("has nothing to compare with"), std::string::npos);
  EXPECT_EQ(error(text + "expected = \"expected.png\"\n"), "");
}

// Scene mistakes are the instructor's, found before any submission is graded.
TEST_F(AssignmentFileTest, ScenesMustLoadAndUseTheSubmissionsFiles) {
  std::ofstream(dir_ / "other.toml") << "[[objects]]\nvertex = \"x.vert\"\nfragment = \"x.frag\"\n";
  std::ofstream(dir_ / "broken.toml") << "[[objects]]\nfragmnet = \"a.frag\"\n";
  std::string text = "[assignment]\nfiles = [\"a.vert\", \"a.frag\"]\n[[tests]]\nname = \"t\"\npoints = 1\ncompile = \"";
  auto referenceError = [&](const std::string& scene) -> std::string {
    try {
      ReferenceImages refs(parse(text + scene + "\"\n"));
    } catch (const ReferenceError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(referenceError("other.toml").find("assignment.toml:3: test 't': its scene"), std::string::npos);
  EXPECT_NE(referenceError("other.toml").find("uses none of the submission's files"), std::string::npos);
  EXPECT_NE(referenceError("broken.toml").find("broken.toml:2:1: error: unknown key 'fragmnet'"), std::string::npos) << referenceError("broken.toml");
  EXPECT_EQ(referenceError("scene.toml"), "");
}

}  // namespace
}  // namespace pipette::grader
