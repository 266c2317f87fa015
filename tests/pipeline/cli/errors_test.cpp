// The catalogue of bad input (docs/errors.md), one test per class, each through the real
// `pipette` command on a file of the hostile corpus (tests/inputs/hostile/): the exit status and
// the words of the message, which names the file and the line where there is one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/pipeline/helpers/pipette_cli.hpp"

namespace pipette::cli::test {
namespace {

const std::string kCorpus = "tests/inputs/hostile/";
const std::string kLambert = " shaders/examples/lambert.vert shaders/examples/lambert.frag";
const std::string kTextured = " shaders/examples/textured.vert shaders/examples/textured.frag --texture uDiffuseMap=";

// `pipette ARGS` fails with `status` and says `message`.
void expectError(const std::string& args, int status, const std::string& message) {
  CliRun r = runPipette(args);
  EXPECT_EQ(r.status, status) << "pipette " << args << ":\n" << r.out;
  EXPECT_NE(r.out.find(message), std::string::npos) << "pipette " << args << ":\n" << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Errors, GlslSyntaxAndTypeErrorsNameFileLineAndColumn) {
  expectError("compile " + kCorpus + "syntax_error.frag", 1, "syntax_error.frag:4:35: error: missing ';'");
  expectError("compile " + kCorpus + "type_error.frag", 1, "type_error.frag:4:9: error: '=': cannot convert from 'vec3' to 'vec4'");
}

TEST(Errors, LinkMismatchNamesBothStages) {
  const std::string pair = kCorpus + "link_mismatch/shader.vert " + kCorpus + "link_mismatch/shader.frag";
  expectError("compile " + pair, 1, "shader.frag:2:9: error: 'vColour' is not written by the vertex shader");
  expectError("render " + pair, 1, "shader.vert:4:6: note: the vertex shader declares no output 'vColour'");
}

TEST(Errors, UnsupportedStagesAreRefusedByName) {
  expectError("compile " + kCorpus + "geometry_stage.geom", 2, "geometry_stage.geom: geometry shaders are not supported");
  expectError("compile " + kCorpus + "tessellation_stage.tesc", 2, "tessellation control shaders are not supported");
  expectError("render " + kCorpus + "compute_stage.comp", 2, "compute_stage.comp: compute shaders are not supported");
}

TEST(Errors, UnsupportedFeaturesAreRefusedAtTheirLine) {
  expectError("compile " + kCorpus + "atomic_counter.frag", 1,
              "atomic_counter.frag:5: error: Pipette cannot run this shader: OpAtomicIAdd is not implemented");
  expectError("compile " + kCorpus + "image_store.frag", 1, "image_store.frag:5: error: Pipette cannot run this shader: OpImageWrite");
  expectError("render " + kCorpus + "double_precision.frag", 1, "double_precision.frag: error: Pipette cannot run this shader: "
              "the shader needs SPIR-V capability 10 (Float64 (double precision))");
}

TEST(Errors, RunawayLoopsStopAtTheirBudget) {
  const std::string budget = "the shader ran past its budget of 1000000 instructions per invocation";
  expectError("render --size 64x48 " + kCorpus + "at_run_time/runaway_loop.frag", 1, "runaway_loop.frag:7: " + budget);
  expectError("render --size 64x48 " + kCorpus + "at_run_time/runaway_one_lane.frag", 1, "runaway_one_lane.frag:7: " + budget);
  expectError("render --size 64x48 " + kCorpus + "at_run_time/runaway_loop.vert " + kCorpus + "valid/white.frag", 1,
              "runaway_loop.vert:6: " + budget);
}

TEST(Errors, AbsurdSizesAreRefusedWithTheLimitBeforeAllocating) {
  expectError("render" + kTextured + kCorpus + "huge_dimensions.png", 1,
              "huge_dimensions.png: cannot decode PNG (the header claims 1000000x1000000: each side must be 1 to 16384 pixels)");
  expectError("render" + kTextured + kCorpus + "huge_dimensions_16bit.png", 1,
              "the header claims 60000x60000: each side must be 1 to 16384 pixels");
  expectError("render" + kTextured + kCorpus + "huge_dimensions.jpg", 1,
              "huge_dimensions.jpg: cannot decode JPEG (the header claims 65500x65500");
  expectError("shader-test " + kCorpus + "absurd_size.shader_test", 1,
              "absurd_size.shader_test:3: SIZE 1000000x1000000: each side must be 1 to 16384 pixels");
  expectError("shader-test " + kCorpus + "large_size.shader_test", 1,
              "SIZE 16384x16384 is 268435456 pixels; Pipette's limit is 67108864 (8192x8192)");
  expectError("shader-test " + kCorpus + "bad_size.shader_test", 1, "bad_size.shader_test:3: SIZE takes a width and a height");
  expectError("render " + kCorpus + "absurd_size.toml", 1, "absurd_size.toml:2:8: error: size 16384x16384 is 268435456 pixels");
  expectError("render --size 10000x10000" + kLambert, 2, "--size 10000x10000 is 100000000 pixels; Pipette's limit is 67108864");
  expectError("compile " + kCorpus + "huge_local_array.frag", 1, "a type of 100000000 components is too large to run");
}

TEST(Errors, GpuImplementationLimitsWarnOrRefuse) {
  expectError("compile " + kCorpus + "too_many_varyings.frag", 1,
              "too_many_varyings.frag: error: the shader uses 132 varying components; "
              "no desktop GPU offers more than 128");
  expectError("compile " + kCorpus + "too_many_samplers.frag", 1, "uses 40 texture units (samplers); no desktop GPU offers more than 32");
  expectError("compile " + kCorpus + "too_many_uniforms.frag", 1, "uses 16400 uniform components outside uniform blocks");
  CliRun warned = runPipette("compile " + kCorpus + "valid/many_varyings.frag");
  EXPECT_EQ(warned.status, 0) << warned.out;
  EXPECT_NE(warned.out.find("many_varyings.frag: warning: the shader uses 64 varying components; OpenGL guarantees only 60 (GL_MAX_VARYING_COMPONENTS)"),
            std::string::npos)
      << warned.out;
}

TEST(Errors, NonFiniteNumbersAreRefused) {
  expectError("render" + kLambert + " --set uLightColor=1,nan,0", 2, "--set uLightColor: 'nan' is not a number");
  expectError("render" + kLambert + " --time inf", 2, "--time takes seconds");
  expectError("render" + kLambert + " --mesh " + kCorpus + "nan_coordinate.obj", 1, "nan_coordinate.obj:3: 'nan' is not a finite number");
  expectError("render" + kLambert + " --mesh " + kCorpus + "overflowing_coordinate.obj", 1,
              "overflowing_coordinate.obj:3: '1e39' is not a finite number");
}

TEST(Errors, MalformedObjNamesTheLine) {
  const std::string render = "render" + kLambert + " --mesh " + kCorpus;
  expectError(render + "non_numeric_coordinate.obj", 1, "non_numeric_coordinate.obj:2: 'zero' is not a finite number");
  expectError(render + "missing_coordinate.obj", 1, "missing_coordinate.obj:2: 'v' takes 3 to 7 numbers (got 2)");
  expectError(render + "index_out_of_range.obj", 1, "index_out_of_range.obj:4: vertex index 7 out of range (3 defined)");
  expectError(render + "non_numeric_index.obj", 1, "non_numeric_index.obj:4: face corner 'x' is not v, v/t, v//n or v/t/n");
  expectError(render + "two_corner_face.obj", 1, "two_corner_face.obj:4: a face needs at least 3 corners (got 2)");
}

TEST(Errors, MalformedImagesAreErrorsNotFallbacks) {
  expectError("render" + kTextured + kCorpus + "truncated.png", 1, "truncated.png: cannot decode PNG");
  expectError("render" + kTextured + kCorpus + "bad_crc.png", 1, "bad_crc.png: cannot decode PNG");
  expectError("render" + kTextured + kCorpus + "not_an_image.png", 1, "not_an_image.png: not a PNG or JPEG image");
  expectError("render" + kTextured + kCorpus + "truncated.jpg", 1, "truncated.jpg: cannot decode JPEG");
}

TEST(Errors, MalformedSceneAndAssignmentFilesNameLineAndColumn) {
  expectError("render " + kCorpus + "unterminated_array.toml", 1, "unterminated_array.toml:2:18: error:");
  expectError("render " + kCorpus + "unknown_key.toml", 1, "unknown_key.toml:2:1: error: unknown key 'colour' in [output]");
  expectError("render " + kCorpus + "bad_mesh.toml", 1, "index_out_of_range.obj:4: vertex index 7 out of range");
  expectError("render " + kCorpus + "wrong_type_uniform.toml", 1, "wrong_type_uniform.toml:7:");
  expectError("grade " + kCorpus + "unterminated_string_assignment.toml " + kCorpus, 2, "unterminated_string_assignment.toml:1:");
}

TEST(Errors, MalformedShaderTestsNameTheLine) {
  expectError("shader-test " + kCorpus + "bad_probe.shader_test", 1, "bad_probe.shader_test:11: expected a number, found 'one'");
}

TEST(Errors, MalformedSpirvThroughCompile) {
  expectError("compile --spirv " + kCorpus + "empty.spv", 1, "empty.spv: error: the file is empty");
  expectError("compile --spirv " + kCorpus + "odd_length.spv", 1, "odd_length.spv: error: the file is 22 bytes");
  expectError("compile --spirv " + kCorpus + "wrong_magic.spv", 1, "wrong_magic.spv: error: byte 0: the magic number is 0xdeadbeef");
  expectError("compile --spirv " + kCorpus + "truncated.spv", 1, "truncated.spv: error: the file has 3 words");
  expectError("compile --spirv " + kCorpus + "bad_id.spv", 1, "ID '11[%11]' has not been defined");
  expectError("compile --spirv " + kCorpus + "invalid_store_type.spv", 1, "does not pass SPIR-V validation");
  CliRun ok = runPipette("compile --spirv " + kCorpus + "valid/white.spv");
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_EQ(ok.out, "ok\n");
}

// Not errors: geometry at the edges of arithmetic is drawn as a GPU draws it, and nothing that
// cannot be drawn reaches the divide. The background colour stays where nothing was drawn.
TEST(Errors, DegenerateGeometryRendersWithoutCrashing) {
  const std::string valid = kCorpus + "valid/";
  const std::string out = tempPath("edge.png");
  CliRun mesh = runPipette("render" + kLambert + " --size 64x48 --mesh " + valid + "degenerate_tiny_enormous.obj -o " + out);
  EXPECT_EQ(mesh.status, 0) << mesh.out;
  for (const char* vert : {"w_near_zero.vert", "behind_camera.vert"}) {
    CliRun r = runPipette("render " + valid + vert + " " + valid + "white.frag --size 64x48 -o " + out);
    EXPECT_EQ(r.status, 0) << vert << ": " << r.out;
    pipeline::PngImage image = pipeline::readPng(out);
    glm::vec3 corner = pixel(image, 0, 0);
    EXPECT_LT(corner.r, 100.0f) << vert << ": the background is dark";
    if (std::string(vert) == "behind_camera.vert")
      for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) ASSERT_EQ(pixel(image, x, y), corner) << x << "," << y;
  }
}

TEST(Errors, MissingPathsAndDirectories) {
  expectError("compile no_such_shader.frag", 1, "no_such_shader.frag: error: cannot read the file");
  expectError("compile --spirv " + kCorpus, 1, "hostile/: error: cannot read the file");
  expectError("render" + kLambert + " --mesh " + kCorpus, 2, "--mesh takes sphere, cube, torus, plane or a FILE.obj (got 'tests/inputs/hostile/')");
  expectError("shader-test " + kCorpus, 1, "hostile/: is a folder, not a .shader_test file");
}

TEST(Errors, OutputsNeverReplaceInputsOrOtherKindsOfFile) {
  const std::string shader = writeTemp("keep.frag", "void main() {}\n");
  expectError("render" + kLambert + " --size 16x16 -o " + shader, 2, "keep.frag: exists and is not a PNG image");
  EXPECT_EQ(readAll(shader), "void main() {}\n");
  expectError("render" + kLambert + " --size 16x16 -o shaders/examples/lambert.frag", 2, "lambert.frag: is one of the inputs");
  expectError("render" + kLambert + " --size 16x16 -o " + kCorpus, 2, "is a directory");
  expectError("render" + kLambert + " --size 16x16 -o " + tempPath("a.png") + " --dump-depth " + tempPath("a.png"), 2,
              "is already the target of another output");
  CliRun forced = runPipette("render" + kLambert + " --size 16x16 -o " + shader + " --force");
  EXPECT_EQ(forced.status, 0) << forced.out;
  EXPECT_TRUE(readAll(shader).starts_with("\x89PNG"));
}

TEST(Errors, ReplacingAPngLeavesNoTemporaryFile) {
  const std::string folder = tempPath("outputs");
  std::filesystem::create_directories(folder);
  const std::string png = folder + "/old.png";
  std::filesystem::copy_file(std::string(PIPETTE_SOURCE_DIR) + "/" + kCorpus + "valid/red_4x4.png", png,
                             std::filesystem::copy_options::overwrite_existing);
  CliRun r = runPipette("render" + kLambert + " --size 16x16 -o " + png);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(pipeline::readPng(png).width, 16u);
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(folder)) ++files;
  EXPECT_EQ(files, 1u);
}

}  // namespace
}  // namespace pipette::cli::test
