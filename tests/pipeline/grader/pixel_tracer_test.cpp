// The grader's pixel explanations end to end: the tracer captures the student's and the
// reference's shader at one pixel with the debugger, and describeFirstDifference names the
// first variable whose value differs, with the cause it guesses.
#include <gtest/gtest.h>

#include "pipeline/grader/pixel_tracer.hpp"
#include "pipeline/grader/trace_analysis.hpp"
#include "pipeline/scene/scene_presets.hpp"

namespace pipette::grader {
namespace {

pipeline::Scene sceneOf(const std::string& fragment) {
  pipeline::Scene scene = pipeline::makeFragmentOnlyScene("phong.frag");
  scene.objects[0].fragment.text = fragment;
  scene.width = scene.height = 16;
  return scene;
}

std::string shader(const std::string& halfway) {
  return "#version 330 core\n"
         "out vec4 fragColor;\n"
         "void main() {\n"
         "  vec3 l = normalize(vec3(gl_FragCoord.xy / 16.0, 1.0));\n"
         "  vec3 v = vec3(0.0, 0.0, 1.0);\n"
         "  vec3 halfway = " + halfway + ";\n"
         "  float spec = pow(max(halfway.z, 0.0), 8.0);\n"
         "  fragColor = vec4(vec3(spec), 1.0);\n"
         "}\n";
}

TEST(PixelTracer, ExplainsTheFirstDifferenceAtAPixel) {
  std::unique_ptr<PixelTracer> tracer = makePixelTracer();
  std::string why;
  auto student = tracer->traceFragment(sceneOf(shader("l + v")), 5, 9, why);
  ASSERT_TRUE(student) << why;
  auto reference = tracer->traceFragment(sceneOf(shader("normalize(l + v)")), 5, 9, why);
  ASSERT_TRUE(reference) << why;
  ASSERT_FALSE(student->empty());
  bool sawHalfway = false;
  for (const TraceStep& s : *student) sawHalfway |= s.variable == "halfway" && s.line == 6 && s.file == "phong.frag";
  EXPECT_TRUE(sawHalfway);
  const std::string difference = describeFirstDifference(*student, *reference);
  EXPECT_NE(difference.find("`halfway` differs at phong.frag:6"), std::string::npos) << difference;
  EXPECT_NE(difference.find("not normalized?"), std::string::npos) << difference;
  EXPECT_FALSE(tracer->traceFragment(sceneOf(shader("l + v")), 99, 0, why));
  EXPECT_FALSE(why.empty());
}

}  // namespace
}  // namespace pipette::grader
