// The explanation's pieces on hand-made pictures: the mismatch region in GL coordinates, the
// worst pixels apart from each other, the hints, the HTML report's sections and images.
#include <gtest/gtest.h>

#include "pipeline/grader/difference_hints.hpp"
#include "pipeline/grader/html_report.hpp"
#include "pipeline/grader/mismatch.hpp"
#include "pipeline/grader/tolerance_metric.hpp"

namespace pipette::grader {
namespace {

TEST(Mismatch, RegionAndWorstPixelsAreInGlCoordinates) {
  Image e(10, 8, {0.5f, 0.5f, 0.5f, 1}), a = e;
  a.set(2, 1, {0.9f, 0.5f, 0.5f, 1});  // row 1 from the top = y 6 from the bottom
  a.set(3, 1, {0.8f, 0.5f, 0.5f, 1});  // next to it: too close to be listed as well
  a.set(8, 7, {0.5f, 0.5f, 0.7f, 1});  // the bottom row = y 0
  ToleranceResult t = compareWithTolerance(e, a, 0.02f, false);
  std::optional<MismatchRegion> r = findMismatch(t.maxChannelDifference, 0.02f);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->pixels, 3u);
  EXPECT_EQ(r->left, 2u);
  EXPECT_EQ(r->right, 8u);
  EXPECT_EQ(r->bottom, 0u);
  EXPECT_EQ(r->top, 6u);
  std::vector<PixelSample> worst = worstPixels(e, a, t.maxChannelDifference, 3, 4);
  ASSERT_EQ(worst.size(), 2u);
  EXPECT_EQ(worst[0].x, 2u);
  EXPECT_EQ(worst[0].y, 6u);
  EXPECT_FLOAT_EQ(worst[0].actual.r, 0.9f);
  EXPECT_EQ(worst[1].x, 8u);
  EXPECT_EQ(worst[1].y, 0u);
  EXPECT_FALSE(findMismatch(compareWithTolerance(e, e, 0.0f, false).maxChannelDifference, 0.0f));
}

TEST(DifferenceHints, BlackPixelsAndAMissingHighlight) {
  Image e(20, 20, {0.3f, 0.3f, 0.3f, 1}), a = e;
  e.set(10, 10, {1, 1, 1, 1});       // a highlight the student does not have
  a.set(1, 19, {0, 0, 0, 1});        // a NaN turned black, at GL (1, 0)
  ToleranceResult t = compareWithTolerance(e, a, 0.01f, false);
  std::vector<std::string> hints = differenceHints(e, a, t.maxChannelDifference, 0.01f);
  ASSERT_EQ(hints.size(), 3u);
  EXPECT_EQ(hints[0].rfind("1 pixels are black in yours but not in the expected picture (the first at (1, 0))", 0), 0u) << hints[0];
  EXPECT_EQ(hints[1].rfind("The expected highlight at (10, 9) is dimmer in yours", 0), 0u) << hints[1];
  EXPECT_NE(hints[2].find("darker"), std::string::npos);
  EXPECT_TRUE(differenceHints(e, e, compareWithTolerance(e, e, 0.01f, false).maxChannelDifference, 0.01f).empty());
}

TEST(HtmlReport, OneSectionPerTestWithEmbeddedImagesAndEscapedText) {
  SubmissionResult r;
  r.assignment = "A & B", r.submission = "<alice>";
  r.tests.resize(2);
  r.tests[0].name = "first", r.tests[0].status = TestStatus::Passed;
  r.tests[1].name = "second", r.tests[1].status = TestStatus::Failed, r.tests[1].details = "x < y";
  r.tests[1].images = {{"expected", Image(4, 4, {1, 0, 0, 1})}, {"actual", Image(4, 4, {0, 1, 0, 1})}};
  std::string html = htmlReport(r, {});
  EXPECT_NE(html.find("<title>A &amp; B: &lt;alice&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<section id=\"test-1\">"), std::string::npos);
  EXPECT_NE(html.find("<section id=\"test-2\">"), std::string::npos);
  EXPECT_EQ(html.find("<section id=\"test-3\">"), std::string::npos);
  EXPECT_NE(html.find("x &lt; y"), std::string::npos);
  size_t images = 0;
  for (size_t at = html.find("src=\"data:image/png;base64,iVBORw0KGgo"); at != std::string::npos; at = html.find("src=\"data:image/png;base64,", at + 1)) ++images;
  EXPECT_EQ(images, 2u);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

}  // namespace
}  // namespace pipette::grader
