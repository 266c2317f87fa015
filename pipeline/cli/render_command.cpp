// `pipette render`: the built-in demo (no files), a vertex + fragment pair on a mesh, a
// fragment-only shader (Shadertoy or Book of Shaders) on a full-screen quad, or a scene file,
// with textures bound to samplers by name or by position; writes the image and any teaching
// views asked for. Diagnostics go to stderr, the names of the files written to stdout; exit 1
// on any error, 2 on a bad command line.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/assets/image_io.hpp"
#include "pipeline/cli/commands.hpp"
#include "pipeline/cli/output_file.hpp"
#include "pipeline/cli/render_options.hpp"
#include "pipeline/scene/picture_warnings.hpp"
#include "pipeline/scene/scene_renderer.hpp"
#include "pipeline/scene/teaching_views.hpp"
#include "pipeline/scene/uniform_feeder.hpp"

namespace pipette::cli {

namespace {

namespace fe = pipette::frontend;
namespace pl = pipette::pipeline;

constexpr const char* kDescription =
    "render shaders to a PNG: the demo, VERT FRAG, a fragment-only shader, a scene\n"
    "  pipette render                    the built-in demo (flat, Gouraud, Phong)\n"
    "  pipette render VERT FRAG          a shader pair on a mesh (--mesh)\n"
    "  pipette render FRAG               a fragment-only shader (Shadertoy or Book of Shaders)\n"
    "  pipette render SCENE.toml         a scene file (docs/scene-format.md)\n"
    "  ... IMAGE.png|.jpg ...            images after the shaders bind u_tex0, u_tex1, ...\n"
    "                                    (and iChannel0..3 for Shadertoy); a FILE.obj is the mesh\n";

// render's own options; the ones it shares with `pipette debug` are RenderInputs
// (render_options.hpp).
struct RenderArgs : RenderInputs {
  std::string output, depthPath, wireframePath, overdrawPath;
  bool optimize = false, listUniforms = false, force = false;
};

void listUniforms() {
  std::printf("Uniforms pipette render feeds when a shader declares them (any stage):\n\n");
  for (const auto& docs : {pl::builtinUniformDocs(), pl::legacyUniformDocs()})
    for (const pl::BuiltinUniformDoc& d : docs)
      std::printf("  %s\n      %s: %s\n", d.names.c_str(), d.type.c_str(), d.value.c_str());
  std::printf("\nA uniform of another name takes any of these values with --bind NAME=BUILTIN\n"
              "(--bind uMyMVP=uModelViewProjection).\n");
  std::printf("\nVertex inputs fed from the mesh, by name (any of the prefixes a, a_, in, in_, i, v, attr,\n"
              "vertex, or none) or else by an explicit layout(location = N):\n"
              "  0 position (aPosition, a_position, inPosition, position, aPos, gl_Vertex)\n"
              "  1 normal   (aNormal, a_normal, normal, gl_Normal)\n"
              "  2 colour   (aColor, a_color, aColour, color, gl_Color)\n"
              "  3 texcoord (aTexCoord, a_texcoord, aUV, uv, texcoord, gl_MultiTexCoord0)\n"
              "  4 tangent  (aTangent, a_tangent; xyz and handedness in w)\n"
              "  bitangent  (aBitangent, a_bitangent, aBinormal, bitangent; by name only):\n"
              "             w * cross(normal, tangent.xyz), w the tangent's handedness\n");
}

// The `pipette debug` command line that renders what this command renders (pipette debug takes
// what render takes), for the hint that names a pixel to debug.
std::string debugCommandFor(const RenderArgs& a) {
  auto quoted = [](const std::string& word) {
    return word.find_first_of(" \t'\"$") == std::string::npos ? word : "'" + word + "'";
  };
  std::string command = "pipette debug";
  for (const std::string& p : a.positional) command += " " + quoted(p);
  auto option = [&](const char* name, const std::string& value) {
    if (!value.empty()) command += std::string(" ") + name + " " + quoted(value);
  };
  option("--mesh", a.meshName == "" || std::find(a.positional.begin(), a.positional.end(), a.meshName) != a.positional.end()
                       ? std::string()
                       : a.meshName);
  option("--size", a.sizeText);
  option("--time", a.timeText);
  option("--mouse", a.mouseText);
  for (const std::string& t : a.setTexts) option("--set", t);
  for (const std::string& t : a.bindTexts) option("--bind", t);
  for (const std::string& t : a.textureArgs) option("--texture", t);
  return command;
}

// Every file the render reads: the command line's and, for a scene, the files it names.
std::vector<std::string> inputFiles(const RenderArgs& a, const pl::Scene& scene, const std::vector<pl::TextureSpec>& textures) {
  std::vector<std::string> inputs = a.positional;
  inputs.push_back(a.meshName);
  auto addTextures = [&](const std::vector<pl::TextureSpec>& specs) {
    for (const pl::TextureSpec& t : specs) inputs.push_back(t.source);
  };
  addTextures(textures);
  addTextures(scene.textures);
  for (const pl::SceneObject& o : scene.objects) {
    inputs.insert(inputs.end(), {o.vertex.path, o.fragment.path, o.mesh.objPath});
    addTextures(o.textures);
  }
  return inputs;
}

// The image and the views asked for, each checked before anything is rendered.
std::string checkOutputs(const RenderArgs& a, const std::vector<std::string>& inputs) {
  std::string output = !a.output.empty() ? a.output : a.files.empty() ? "pipette-demo.png" : "pipette-render.png";
  std::vector<std::string> taken;
  checkOutputPath(output, a.output.empty() ? "the default output" : "-o", OutputKind::Png, inputs, taken, a.force);
  const std::pair<const std::string&, const char*> views[] = {
      {a.depthPath, "--dump-depth"}, {a.wireframePath, "--dump-wireframe"}, {a.overdrawPath, "--dump-overdraw"}};
  for (const auto& [path, option] : views)
    if (!path.empty()) checkOutputPath(path, option, OutputKind::Png, inputs, taken, a.force);
  return output;
}

bool writeImages(const RenderArgs& a, const std::string& output, const pl::SceneImages& images, double seconds) {
  try {
    writeReplacing(output, [&](const std::string& file) { pl::writePng(file, images.image->colorTarget(0)); });
    std::printf("wrote %s (%ux%u; %llu triangles, %llu fragments shaded, %.2f s)\n", output.c_str(),
                images.image->width(), images.image->height(), (unsigned long long)images.stats.trianglesRasterized,
                (unsigned long long)images.stats.fragmentsShaded, seconds);
    if (a.files.empty())
      std::printf("  the same sphere shaded flat (one colour per triangle), Gouraud (lighting per vertex) and Phong\n"
                  "  (lighting per pixel), with shaders/examples/{flat,gouraud,phong}.{vert,frag}\n");
    if (!a.depthPath.empty()) {
      writeReplacing(a.depthPath, [&](const std::string& file) { pl::writeDepthPng(file, images.image->depthBuffer(), 1.0f); });
      std::printf("wrote %s (depth: near bright, far dark, background black)\n", a.depthPath.c_str());
    }
    if (!a.wireframePath.empty()) {
      writeReplacing(a.wireframePath, [&](const std::string& file) { pl::writePng(file, images.wireframe->colorTarget(0)); });
      std::printf("wrote %s (triangle edges over the image)\n", a.wireframePath.c_str());
    }
    if (!a.overdrawPath.empty()) {
      writeReplacing(a.overdrawPath, [&](const std::string& file) {
        pl::writePng(file, pl::overdrawImage(images.overdraw, images.image->width(), images.image->height()));
      });
      std::printf("wrote %s (fragments shaded per pixel)\n", a.overdrawPath.c_str());
    }
  } catch (const std::runtime_error& e) {  // ImageIoError, or the rename
    std::fprintf(stderr, "pipette render: %s\n", e.what());
    return false;
  }
  return true;
}

int runRender(RenderArgs& a) {
  checkRenderInputs(a);
  if (a.listUniforms) return listUniforms(), 0;
  pl::SceneRenderOptions options = renderOptionsFor(a);
  std::optional<pl::Scene> scene = buildScene(a);
  if (!scene) return 1;
  const std::string output = checkOutputs(a, inputFiles(a, *scene, options.textures));
  options.optimize = a.optimize;
  options.wireframe = !a.wireframePath.empty();
  options.overdraw = !a.overdrawPath.empty();
  pl::SceneRenderer renderer(std::move(*scene), options);
  std::vector<fe::Diagnostic> diagnostics;
  bool prepared = renderer.prepare(diagnostics);
  std::fputs(fe::formatDiagnostics(diagnostics).c_str(), stderr);
  if (!prepared) return 1;
  pl::SceneImages images;
  std::string error;
  auto start = std::chrono::steady_clock::now();
  if (!renderer.render(images, error)) return std::fprintf(stderr, "%s\n", error.c_str()), 1;
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fputs(fe::formatDiagnostics(pl::pictureWarnings(renderer.drawnObjects(images), images.image->height(),
                                                       debugCommandFor(a))).c_str(),
             stderr);
  return writeImages(a, output, images, seconds) ? 0 : 1;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* c = app.add_subcommand("render", kDescription);
  c->footer("The files written are named on stdout, diagnostics go to stderr (file:line:col).\n"
            "Exit status: 0, 1 on an error (compile, link, uniform, scene file, a shader past its\n"
            "instruction budget, an unwritable file), 2 on a bad command line.");
  addRenderFileOption(*c, *a);
  c->add_option("-o,--output", a->output,
                "the image to write (default pipette-demo.png for the demo, else\npipette-render.png); an existing PNG "
                "is replaced, any other file only with --force")
      ->type_name("FILE");
  addRenderInputOptions(*c, *a);
  c->add_option("--dump-depth", a->depthPath, "the depth buffer as a grey image (near bright, far dark)")->type_name("FILE");
  c->add_option("--dump-wireframe", a->wireframePath, "the image with every triangle's edges drawn over it")
      ->type_name("FILE");
  c->add_option("--dump-overdraw", a->overdrawPath, "fragments shaded per pixel as a heat map with a legend")
      ->type_name("FILE");
  c->add_flag("--force", a->force, "replace output files even when they are not PNG images");
  c->add_flag("--optimize", a->optimize, "run spirv-opt on the shaders first (faster, same picture)");
  c->add_flag("--list-uniforms", a->listUniforms, "the uniforms and attributes pipette feeds, and exit");
  return {c, [a] { return runRender(*a); }};
}

}  // namespace pipette::cli
