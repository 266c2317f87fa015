// `pipette render`: the built-in demo (no files), a vertex + fragment pair on a mesh, a
// fragment-only shader (Shadertoy or Book of Shaders) on a full-screen quad, or a scene file,
// with textures bound to samplers by name or by position; writes the image and any teaching
// views asked for. Diagnostics go to stderr, the names of the files written to stdout; exit 1
// on any error, 2 on a bad command line.
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "frontend/shader_source.hpp"
#include "pipeline/assets/image_io.hpp"
#include "pipeline/image_limits.hpp"
#include "pipeline/cli/commands.hpp"
#include "pipeline/cli/output_file.hpp"
#include "pipeline/scene/demo.hpp"
#include "pipeline/scene/scene_file.hpp"
#include "pipeline/scene/scene_presets.hpp"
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

// The options as typed, and what they mean once checked (checkArgs).
struct RenderArgs {
  std::vector<std::string> positional;  // shaders or a scene, images and a mesh, as given
  std::string output, depthPath, wireframePath, overdrawPath, meshName;
  std::string sizeText, timeText, mouseText, threadsText, filter, wrap;
  std::vector<std::string> setTexts, textureArgs;
  bool optimize = false, listUniforms = false, force = false;
  // Checked:
  std::vector<std::string> files, images;  // shader or scene files; positional images
  std::optional<std::pair<uint32_t, uint32_t>> size;
  std::vector<pl::UniformSetting> sets;
  std::optional<float> time;
  std::optional<glm::vec2> mouse;
  unsigned threads = 0;
};

// "uTint=1,0.5,0" -> name and values; true/false are 1/0.
pl::UniformSetting parseSet(const std::string& text) {
  size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw UsageError("--set takes NAME=V[,V...], like --set uTint=1,0.5,0 (got '" + text + "')");
  pl::UniformSetting s;
  s.name = text.substr(0, eq);
  s.argument = "--set " + text;
  std::string_view rest = std::string_view(text).substr(eq + 1);
  while (true) {
    size_t comma = rest.find(',');
    std::string_view item = rest.substr(0, comma);
    double v = 0;
    if (item == "true" || item == "false") v = item == "true" ? 1 : 0;
    else if (!parseNumber(item, v)) throw UsageError("--set " + s.name + ": '" + std::string(item) + "' is not a number");
    s.values.push_back(v);
    s.allIntegers = s.allIntegers && v == double(int64_t(v));
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  return s;
}

std::pair<uint32_t, uint32_t> parseSize(const std::string& text) {
  size_t x = text.find_first_of("xX");
  double w = 0, h = 0;
  if (x == std::string::npos || !parseNumber(text.substr(0, x), w) || !parseNumber(text.substr(x + 1), h))
    throw UsageError("--size takes WIDTHxHEIGHT in pixels, like --size 800x600 (got '" + text + "')");
  // The range first: only then may the sides be cast to integers to see that they are whole.
  if (w < 1 || h < 1 || w > 16384 || h > 16384) throw UsageError("--size " + text + ": each side must be 1 to 16384 pixels");
  if (w != std::floor(w) || h != std::floor(h))
    throw UsageError("--size takes WIDTHxHEIGHT in whole pixels, like --size 800x600 (got '" + text + "')");
  if (std::optional<std::string> problem = pl::imageSizeProblem(uint64_t(w), uint64_t(h)))
    throw UsageError("--size " + *problem);
  return {uint32_t(w), uint32_t(h)};
}

glm::vec2 parseMouse(const std::string& text) {
  size_t comma = text.find(',');
  double x = 0, y = 0;
  if (comma == std::string::npos || !parseNumber(text.substr(0, comma), x) || !parseNumber(text.substr(comma + 1), y))
    throw UsageError("--mouse takes X,Y in pixels, like --mouse 400,300 (got '" + text + "')");
  return glm::vec2(float(x), float(y));
}

bool isImageFile(const std::string& path) {
  std::string lower = path;
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  return lower.ends_with(".png") || lower.ends_with(".jpg") || lower.ends_with(".jpeg");
}

// The values of the options, and the positional files sorted: images bind samplers in order,
// a .obj is the mesh (glslViewer's convention), the rest are shaders or a scene file.
void checkArgs(RenderArgs& a) {
  for (const std::string& text : a.setTexts) a.sets.push_back(parseSet(text));
  if (!a.sizeText.empty()) a.size = parseSize(a.sizeText);
  if (!a.mouseText.empty()) a.mouse = parseMouse(a.mouseText);
  double seconds = 0;
  if (!a.timeText.empty() && !parseNumber(a.timeText, seconds)) throw UsageError("--time takes seconds, like --time 1.5");
  if (!a.timeText.empty()) a.time = float(seconds);
  if (!a.threadsText.empty()) {
    std::optional<unsigned> n = parseCount(a.threadsText, 1, 256);
    if (!n) throw UsageError("--threads takes a whole number from 1 to 256");
    a.threads = *n;
  }
  for (const std::string& arg : a.positional) {
    if (isImageFile(arg)) {
      a.images.push_back(arg);
    } else if (arg.ends_with(".obj") || arg.ends_with(".OBJ")) {
      if (!a.meshName.empty()) throw UsageError("give one mesh (--mesh or a FILE.obj), not two");
      a.meshName = arg;
    } else {
      a.files.push_back(arg);
    }
  }
  if (a.files.size() > 2) throw UsageError("give at most two shader files (vertex, then fragment), or one scene file");
  for (const std::string& file : a.files)
    if (const char* stage = unsupportedStageOf(file)) throw UsageError(unsupportedStageMessage(file, stage));
  if (a.files.empty() && !a.images.empty())
    throw UsageError(a.images[0] + ": an image binds a sampler of the shaders; give the shaders first (pipette render "
                     "SHADER.frag " + a.images[0] + ")");
}

// One --texture option word: a filter, a wrap mode, srgb, or border=R:G:B:A.
void applyTextureOption(const std::string& word, pl::TextureOptions& o, const std::string& argument) {
  if (auto f = pl::parseTextureFilter(word)) {
    o.minFilter = f->first, o.magFilter = f->second;
  } else if (auto w = pl::parseTextureWrap(word)) {
    o.wrap = *w;
  } else if (word == "srgb") {
    o.srgb = true;
  } else if (word.starts_with("border=")) {
    std::string rest = word.substr(7);
    for (int c = 0; c < 4; ++c) {
      size_t colon = rest.find(':');
      double v = 0;
      if (!parseNumber(rest.substr(0, colon), v) || (c < 3 && colon == std::string::npos))
        throw UsageError(argument + ": border takes R:G:B:A, like border=1:0:0:1");
      o.borderColor[c] = float(v);
      rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
    }
  } else {
    throw UsageError(argument + ": '" + word + "' is not a filter (" + pl::kTextureFilterNames + "), a wrap mode (" +
                     pl::kTextureWrapNames + "), srgb or border=R:G:B:A");
  }
}

// --texture NAME=IMAGE[,OPTION...] and the positional images (u_tex0.., iChannel0..3), with
// the --filter and --wrap defaults applied first.
std::vector<pl::TextureSpec> buildTextureSpecs(const RenderArgs& a) {
  pl::TextureOptions defaults;
  if (!a.filter.empty() && !pl::parseTextureFilter(a.filter))
    throw UsageError("--filter takes one of: " + std::string(pl::kTextureFilterNames));
  if (!a.filter.empty()) std::tie(defaults.minFilter, defaults.magFilter) = *pl::parseTextureFilter(a.filter);
  if (!a.wrap.empty() && !pl::parseTextureWrap(a.wrap))
    throw UsageError("--wrap takes one of: " + std::string(pl::kTextureWrapNames));
  if (!a.wrap.empty()) defaults.wrap = *pl::parseTextureWrap(a.wrap);
  std::vector<pl::TextureSpec> out;
  for (size_t i = 0; i < a.images.size(); ++i)
    for (std::string name : {"u_tex" + std::to_string(i), i < 4 ? "iChannel" + std::to_string(i) : std::string()}) {
      if (name.empty()) continue;
      out.push_back(pl::TextureSpec{name, a.images[i], defaults, true, "", 0, 0, a.images[i]});
    }
  for (const std::string& text : a.textureArgs) {
    const std::string argument = "--texture " + text;
    size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
      throw UsageError("--texture takes NAME=IMAGE[,OPTION...], like --texture uTex=brick.png,nearest (got '" + text + "')");
    pl::TextureSpec spec{text.substr(0, eq), "", defaults, false, "", 0, 0, argument};
    std::string rest = text.substr(eq + 1);
    size_t comma = rest.find(',');
    spec.source = rest.substr(0, comma);
    while (comma != std::string::npos) {
      rest = rest.substr(comma + 1);
      comma = rest.find(',');
      applyTextureOption(rest.substr(0, comma), spec.options, argument);
    }
    out.push_back(spec);
  }
  return out;
}

void listUniforms() {
  std::printf("Uniforms pipette render feeds when a shader declares them (any stage):\n\n");
  for (const auto& docs : {pl::builtinUniformDocs(), pl::legacyUniformDocs()})
    for (const pl::BuiltinUniformDoc& d : docs)
      std::printf("  %s\n      %s: %s\n", d.names.c_str(), d.type.c_str(), d.value.c_str());
  std::printf("\nVertex inputs fed from the mesh, by name (any of the prefixes a, a_, in, in_, i, v, attr,\n"
              "vertex, or none) or else by an explicit layout(location = N):\n"
              "  0 position (aPosition, a_position, inPosition, position, aPos, gl_Vertex)\n"
              "  1 normal   (aNormal, a_normal, normal, gl_Normal)\n"
              "  2 colour   (aColor, a_color, aColour, color, gl_Color)\n"
              "  3 texcoord (aTexCoord, a_texcoord, aUV, uv, texcoord, gl_MultiTexCoord0)\n"
              "  4 tangent  (aTangent, a_tangent; xyz and handedness in w)\n");
}

bool isSceneFile(const std::string& path) { return path.ends_with(".toml"); }

// The scene the files name, with the command line's size, time and mouse applied; nothing
// (the message printed) when a scene file is wrong.
std::optional<pl::Scene> buildScene(const RenderArgs& a) {
  std::optional<pl::MeshSpec> mesh = pl::meshSpecFromName(a.meshName.empty() ? "sphere" : a.meshName);
  if (!mesh) throw UsageError("--mesh takes sphere, cube, torus, plane or a FILE.obj (got '" + a.meshName + "')");
  pl::Scene scene;
  if (a.files.empty()) {
    scene = a.size ? pl::makeDemoScene(a.size->first, a.size->second) : pl::makeDemoScene();
    if (!a.meshName.empty())
      for (pl::SceneObject& o : scene.objects) o.mesh = *mesh;
  } else if (a.files.size() == 1 && isSceneFile(a.files[0])) {
    if (!a.meshName.empty()) throw UsageError("--mesh is for VERT FRAG; a scene file names each object's mesh");
    try {
      scene = pl::loadSceneFile(a.files[0]);
    } catch (const pl::SceneError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return std::nullopt;
    }
  } else if (a.files.size() == 1) {
    if (fe::stageFromPath(a.files[0]) == fe::ShaderStage::Vertex)
      throw UsageError("'" + a.files[0] + "' is a vertex shader; give a fragment shader too (VERT FRAG)");
    scene = pl::makeFragmentOnlyScene(a.files[0]);
  } else {
    if (fe::stageFromPath(a.files[0]) == fe::ShaderStage::Fragment &&
        fe::stageFromPath(a.files[1]) == fe::ShaderStage::Vertex)
      throw UsageError("give the vertex shader first: pipette render " + a.files[1] + " " + a.files[0]);
    scene = pl::makeShaderPairScene(a.files[0], a.files[1], *mesh);
  }
  if (a.size && !a.files.empty()) scene.width = a.size->first, scene.height = a.size->second;
  if (a.time) scene.time = *a.time;
  if (a.mouse) scene.mouse = *a.mouse;
  return scene;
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
  checkArgs(a);
  if (a.listUniforms) return listUniforms(), 0;
  pl::SceneRenderOptions options;
  options.textures = buildTextureSpecs(a);
  std::optional<pl::Scene> scene = buildScene(a);
  if (!scene) return 1;
  const std::string output = checkOutputs(a, inputFiles(a, *scene, options.textures));
  options.threads = a.threads;
  options.optimize = a.optimize;
  options.overrides = a.sets;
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
  return writeImages(a, output, images, seconds) ? 0 : 1;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* c = app.add_subcommand("render", kDescription);
  c->footer("The files written are named on stdout, diagnostics go to stderr (file:line:col).\n"
            "Exit status: 0, 1 on an error (compile, link, uniform, scene file, a shader past its\n"
            "instruction budget, an unwritable file), 2 on a bad command line.");
  c->add_option("FILE", a->positional, "shaders or a scene file, then images and an .obj mesh")->type_name("");
  c->add_option("-o,--output", a->output,
                "the image to write (default pipette-demo.png for the demo, else\npipette-render.png); an existing PNG "
                "is replaced, any other file only with --force")
      ->type_name("FILE");
  c->add_option("--mesh", a->meshName, "sphere (default), cube, torus, plane, or FILE.obj")->type_name("M");
  c->add_option("--size", a->sizeText, "image size in pixels (default 800x600; the demo 1200x400)")->type_name("WxH");
  c->add_option("--set", a->setTexts, "set a uniform (repeatable; matrices column by column; true/false)")
      ->type_name("NAME=V[,V...]")
      ->allow_extra_args(false);
  c->add_option("--texture", a->textureArgs,
                "bind a PNG/JPEG (or checkerboard, rgbw, uv) to sampler NAME (repeatable;\nNAME[i] for an array "
                "element); options: a filter, a wrap mode, srgb,\nborder=R:G:B:A. Cube maps are strips of six faces "
                "+X -X +Y -Y +Z -Z")
      ->type_name("NAME=IMAGE[,OPTION...]")
      ->allow_extra_args(false);
  c->add_option("--filter", a->filter, "default filter: nearest, linear, trilinear (default), or a GL name")->type_name("F");
  c->add_option("--wrap", a->wrap, "default wrap: repeat (default), mirrored_repeat, clamp_to_edge,\nclamp_to_border")
      ->type_name("W");
  c->add_option("--time", a->timeText, "the time uniforms (uTime, u_time, iTime; default 0)")->type_name("SECONDS");
  c->add_option("--mouse", a->mouseText, "the mouse uniforms, in pixels from the bottom-left")->type_name("X,Y");
  c->add_option("--threads", a->threadsText, "shading threads (default: all cores; the image is the same)")->type_name("N");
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
