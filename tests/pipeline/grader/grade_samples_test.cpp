// The blinn-phong example graded end to end: each sample submission's score, status and
// explanation, and every platform format written for each, validated against the fields the
// platform documents (platform_schema.hpp).
#include <map>

#include <gtest/gtest.h>

#include "pipeline/grader/assignment_file.hpp"
#include "pipeline/grader/data_url.hpp"
#include "pipeline/grader/output_formats.hpp"
#include "pipeline/grader/reference_images.hpp"
#include "pipeline/grader/submission_grader.hpp"
#include "pipeline/grader/test_runner.hpp"
#include "tests/pipeline/grader/platform_schema.hpp"

namespace pipette::grader {
namespace {

const std::string kAssignment = std::string(PIPETTE_SOURCE_DIR) + "/shaders/assignments/blinn-phong";

class GradeSamples : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    assignment_ = new Assignment(loadAssignmentFile(kAssignment));
    references_ = new ReferenceImages(*assignment_);
    results_ = new std::map<std::string, SubmissionResult>;
    for (const char* s : {"right", "unnormalized-normal", "wrong-half-vector", "does-not-compile", "loops-forever", "writes-nan"})
      (*results_)[s] = gradeSubmission(*assignment_, *references_, kAssignment + "/submissions/" + s);
  }
  static const SubmissionResult& result(const std::string& s) { return results_->at(s); }
  static const TestOutcome& test(const std::string& s, const std::string& name) {
    for (const TestOutcome& t : result(s).tests)
      if (t.name == name) return t;
    throw std::runtime_error("no test " + name);
  }
  static Assignment* assignment_;
  static ReferenceImages* references_;
  static std::map<std::string, SubmissionResult>* results_;
};
Assignment* GradeSamples::assignment_ = nullptr;
ReferenceImages* GradeSamples::references_ = nullptr;
std::map<std::string, SubmissionResult>* GradeSamples::results_ = nullptr;

TEST_F(GradeSamples, TheRightSubmissionGetsEveryPoint) {
  const SubmissionResult& r = result("right");
  EXPECT_TRUE(r.gradable);
  EXPECT_DOUBLE_EQ(r.score, 11.0);
  EXPECT_DOUBLE_EQ(r.maxScore, 11.0);
  for (const TestOutcome& t : r.tests) EXPECT_EQ(t.status, TestStatus::Passed) << t.name << ": " << t.summary;
}

TEST_F(GradeSamples, AnUnnormalizedNormalLosesTheHighlightWithAnExplanation) {
  EXPECT_EQ(test("unnormalized-normal", "compiles").status, TestStatus::Passed);
  const TestOutcome& s = test("unnormalized-normal", "specular highlight");
  EXPECT_EQ(s.status, TestStatus::Failed);
  EXPECT_LT(s.score, 4.0);
  ASSERT_TRUE(s.explanation.region);
  EXPECT_GT(s.explanation.region->pixels, 1000u);
  EXPECT_LE(s.explanation.region->right, 159u);
  EXPECT_EQ(s.explanation.worstPixels.size(), 3u);
  EXPECT_NE(s.details.find("Worst pixels:"), std::string::npos);
  ASSERT_GE(s.images.size(), 4u);  // expected, actual, difference, crop
  EXPECT_EQ(s.images[0].label, "expected");
  EXPECT_EQ(s.images[2].label, "difference");
}

TEST_F(GradeSamples, AWrongHalfVectorFailsTheSpecularTestsOnly) {
  EXPECT_EQ(test("wrong-half-vector", "diffuse and ambient").status, TestStatus::Passed);
  EXPECT_DOUBLE_EQ(test("wrong-half-vector", "specular highlight").score, 0.0);
  EXPECT_EQ(test("wrong-half-vector", "the light's direction").status, TestStatus::Failed);
  const TestOutcome& torus = test("wrong-half-vector", "torus, another view");
  EXPECT_GT(torus.score, 0.0);  // partial credit from FLIP
  EXPECT_LT(torus.score, 2.0);
}

TEST_F(GradeSamples, ACompileErrorIsFeedbackWithTheLineAndNoAttemptLost) {
  const SubmissionResult& r = result("does-not-compile");
  EXPECT_FALSE(r.gradable);
  ASSERT_FALSE(r.formatErrors.empty());
  EXPECT_EQ(r.formatErrors[0].rfind("phong.frag:20:47: error: missing ';'", 0), 0u) << r.formatErrors[0];
  EXPECT_NE(r.formatErrors[0].find("^"), std::string::npos);  // the caret under the column
  EXPECT_EQ(test("does-not-compile", "compiles").status, TestStatus::Error);
  EXPECT_EQ(test("does-not-compile", "specular highlight").status, TestStatus::NotRun);
  EXPECT_NE(test("does-not-compile", "specular highlight").summary.find("needs 'compiles'"), std::string::npos);
  EXPECT_DOUBLE_EQ(r.score, 0.0);
  nlohmann::json pl = toPrairieLearn(r, {});
  EXPECT_FALSE(pl["gradable"].get<bool>());
  EXPECT_EQ(pl["format_errors"][0].get<std::string>(), r.formatErrors[0]);
}

TEST_F(GradeSamples, AnEndlessLoopStopsAtItsLine) {
  const TestOutcome& t = test("loops-forever", "diffuse and ambient");
  EXPECT_EQ(t.status, TestStatus::Failed);
  EXPECT_DOUBLE_EQ(t.score, 0.0);
  EXPECT_NE(t.details.find("phong.frag:23"), std::string::npos) << t.details;
  EXPECT_NE(t.details.find("budget of 200000 instructions"), std::string::npos);  // the assignment's [limits]
  EXPECT_EQ(test("loops-forever", "compiles").status, TestStatus::Passed);
}

TEST_F(GradeSamples, NanOnTheDarkSideFailsThePicturesAndIsNamed) {
  EXPECT_EQ(test("writes-nan", "diffuse and ambient").status, TestStatus::Failed);
  const TestOutcome& t = test("writes-nan", "specular highlight");
  EXPECT_DOUBLE_EQ(t.score, 0.0);
  // The float render's count replaces the picture-only guess about black pixels.
  EXPECT_EQ(t.details.find("pixels are black in yours"), std::string::npos) << t.details;
  EXPECT_NE(t.details.find(" pixels of your output are NaN or infinite (the first at ("), std::string::npos) << t.details;
  EXPECT_GT(t.explanation.nonFinitePixels, 100u);
  EXPECT_EQ(test("wrong-half-vector", "specular highlight").explanation.nonFinitePixels, 0u);
  EXPECT_EQ(test("unnormalized-normal", "specular highlight").details.find("are black in yours"), std::string::npos);
}

TEST_F(GradeSamples, AMissingHighlightIsCalledOut) {
  for (const char* s : {"unnormalized-normal", "wrong-half-vector"}) {
    const std::string& d = test(s, "specular highlight").details;
    EXPECT_NE(d.find("The expected highlight at ("), std::string::npos) << s << ": " << d;
    EXPECT_NE(d.find("your picture is darker"), std::string::npos) << s;
  }
  EXPECT_EQ(test("right", "specular highlight").details, "");
}

TEST_F(GradeSamples, EveryFormatConformsToItsPlatformForEverySample) {
  for (const auto& [name, r] : *results_) {
    for (bool student : {false, true}) {
      OutputOptions o;
      o.student = student;
      EXPECT_EQ(test::checkGradescope(toGradescope(r, o)), test::Problems{}) << name;
      EXPECT_EQ(test::checkPrairieLearn(toPrairieLearn(r, o)), test::Problems{}) << name;
      EXPECT_EQ(test::checkClassroom(toClassroom(r, o)), test::Problems{}) << name;
    }
    nlohmann::json gs = toGradescope(r, {});
    double sum = 0;
    for (const auto& t : gs["tests"]) sum += t["score"].get<double>();
    EXPECT_NEAR(sum, gs["score"].get<double>(), 1e-9) << name;
    nlohmann::json cl = toClassroom(r, {});
    EXPECT_EQ(cl["status"], r.gradable ? (r.score == r.maxScore ? "pass" : "fail") : "error") << name;
    // The merge reads back what a batch wrote: everything but the explanations.
    nlohmann::ordered_json written = toJson(r);
    for (auto& t : written["tests"]) t.erase("explanation");
    EXPECT_EQ(toJson(fromJson(nlohmann::json::parse(toJson(r).dump()))).dump(), written.dump()) << name;
  }
}

TEST_F(GradeSamples, FailedTestsCarryTheirImagesAsDataUrlsWithinTheBudget) {
  nlohmann::json pl = toPrairieLearn(result("wrong-half-vector"), {});
  size_t images = 0;
  for (const auto& t : pl["tests"]) images += t["images"].size();
  EXPECT_GE(images, 4u);
  nlohmann::json gs = toGradescope(result("wrong-half-vector"), {});
  EXPECT_NE(gs["tests"][2]["output"].get<std::string>().find("<img alt=\"expected\" src=\"data:image/png;base64,iVBOR"), std::string::npos);
  OutputOptions tight;
  tight.imageBudget = 20000;
  nlohmann::json small = toPrairieLearn(result("wrong-half-vector"), tight);
  EXPECT_LT(small.dump().size(), 40000u);
  EXPECT_NE(small["message"].get<std::string>().find("images left out"), std::string::npos);
}

TEST_F(GradeSamples, StudentsSeeHiddenTestsPointsButNotTheirDetails) {
  const SubmissionResult& r = result("wrong-half-vector");
  OutputOptions student;
  student.student = true;
  std::string text = formatText(r, student);
  EXPECT_NE(text.find("torus, another view"), std::string::npos);
  EXPECT_NE(text.find("details hidden (after_due_date)"), std::string::npos);
  EXPECT_EQ(formatText(r, {}).find("details hidden"), std::string::npos);
  nlohmann::json gs = toGradescope(r, student);
  EXPECT_EQ(gs["tests"][4]["visibility"], "after_due_date");  // Gradescope enforces it itself
}

}  // namespace
}  // namespace pipette::grader

namespace pipette::grader {
namespace {

// The fragment-only assignment: graded against its PNG with SSIM, and with a .shader_test
// whose [fragment shader file] is the submission's; probe failures keep the instructor's
// line numbers.
TEST(GradeCircleGrid, ScoresAgainstTheReferencePngAndThePiglitProbes) {
  const std::string dir = std::string(PIPETTE_SOURCE_DIR) + "/shaders/assignments/circle-grid";
  Assignment a = loadAssignmentFile(dir);
  ReferenceImages refs(a);
  SubmissionResult right = gradeSubmission(a, refs, dir + "/submissions/right");
  EXPECT_DOUBLE_EQ(right.score, 6.0);
  SubmissionResult four = gradeSubmission(a, refs, dir + "/submissions/four-by-four");
  EXPECT_DOUBLE_EQ(four.score, 1.0);
  ASSERT_EQ(four.tests.size(), 3u);
  EXPECT_EQ(four.tests[1].metric, "ssim");
  EXPECT_LT(*four.tests[1].metricValue, 0.5);
  EXPECT_NE(four.tests[2].details.find("line 16: probe at (125, 125)"), std::string::npos) << four.tests[2].details;
}

TEST(GradeCircleGrid, SubstitutedShaderTestsMapLinesBack) {
  SubstitutedShaderTest s = substituteShaderFiles("[require]\n[fragment shader file]\nf.frag\n[test]\nprobe\n", {{"f.frag", "a\nb\nc\n"}});
  EXPECT_EQ(s.text, "[require]\n[fragment shader]\na\nb\nc\n[test]\nprobe\n");
  EXPECT_EQ(s.originalLine, (std::vector<int>{1, 2, 0, 0, 0, 4, 5}));
  EXPECT_EQ(substituteShaderFiles("[vertex shader file]\nother.vert\n", {}).text, "[vertex shader file]\nother.vert\n");
}

}  // namespace
}  // namespace pipette::grader
