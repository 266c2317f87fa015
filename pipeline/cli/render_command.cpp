// `pipette render`: the built-in demo (no files), a vertex + fragment pair on a mesh, a
// fragment-only shader (Shadertoy or Book of Shaders) on a full-screen quad, or a scene file,
// with textures bound to samplers by name or by position; writes the image and any teaching
// views asked for. Diagnostics go to stderr, the names of
// the files written to stdout; exit 1 on any error, 2 on a bad command line.
#include <cctype>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "frontend/shader_source.hpp"
#include "pipeline/cli/commands.hpp"
#include "pipeline/scene/demo.hpp"
#include "pipeline/assets/image_io.hpp"
#include "pipeline/scene/scene_file.hpp"
#include "pipeline/scene/scene_presets.hpp"
#include "pipeline/scene/scene_renderer.hpp"
#include "pipeline/scene/teaching_views.hpp"
#include "pipeline/scene/uniform_feeder.hpp"

namespace pipette::cli {

namespace {

namespace fe = pipette::frontend;
namespace pl = pipette::pipeline;

constexpr const char* kUsage =
    "usage: pipette render                              the built-in demo (flat, Gouraud, Phong)\n"
    "       pipette render VERT FRAG [--mesh M]         a shader pair on a mesh\n"
    "       pipette render FRAG                         a fragment-only shader (Shadertoy or Book of Shaders)\n"
    "       pipette render SCENE.toml                   a scene file (docs/scene-format.md)\n"
    "       ... IMAGE.png|.jpg ...                      images after the shaders bind u_tex0, u_tex1, ...\n"
    "                                                   (and iChannel0..3 for Shadertoy); a FILE.obj is the mesh\n"
    "options:\n"
    "  -o, --output FILE        the image to write (default pipette-demo.png for the demo, else\n"
    "                           pipette-render.png); an existing file is replaced\n"
    "  --mesh M                 sphere (default), cube, torus, plane, or FILE.obj\n"
    "  --size WxH               image size in pixels (default 800x600; the demo 1200x400)\n"
    "  --set NAME=V[,V...]      set a uniform (repeatable; matrices column by column; true/false)\n"
    "  --texture NAME=IMAGE[,OPTION...]\n"
    "                           bind a PNG/JPEG (or checkerboard, rgbw, uv) to sampler NAME (repeatable;\n"
    "                           NAME[i] for an array element); options: a filter, a wrap mode, srgb,\n"
    "                           border=R:G:B:A. Cube maps are strips of six faces +X -X +Y -Y +Z -Z\n"
    "  --filter F               default filter: nearest, linear, trilinear (default), or a GL name\n"
    "  --wrap W                 default wrap: repeat (default), mirrored_repeat, clamp_to_edge, clamp_to_border\n"
    "  --time SECONDS           the time uniforms (uTime, u_time, iTime; default 0)\n"
    "  --mouse X,Y              the mouse uniforms, in pixels from the bottom-left\n"
    "  --threads N              shading threads (default: all cores; the image is the same)\n"
    "  --dump-depth FILE        the depth buffer as a grey image (near bright, far dark)\n"
    "  --dump-wireframe FILE    the image with every triangle's edges drawn over it\n"
    "  --dump-overdraw FILE     fragments shaded per pixel as a heat map with a legend\n"
    "  --optimize               run spirv-opt on the shaders first (faster, same picture)\n"
    "  --list-uniforms          the uniforms and attributes pipette feeds, and exit\n";

struct RenderArgs {
  std::vector<std::string> files;
  std::string output, depthPath, wireframePath, overdrawPath, meshName;
  std::optional<std::pair<uint32_t, uint32_t>> size;
  std::vector<pl::UniformSetting> sets;
  std::vector<std::string> textureArgs, images;  // --texture values; positional images
  std::optional<std::string> filter, wrap;
  std::optional<float> time;
  std::optional<glm::vec2> mouse;
  unsigned threads = 0;
  bool optimize = false, listUniforms = false, help = false;
};

bool usageError(const std::string& message) {
  std::fprintf(stderr, "pipette render: %s\n(`pipette render --help` lists the options)\n", message.c_str());
  return false;
}

bool parseNumber(std::string_view text, double& out) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end;
}

// "uTint=1,0.5,0" -> name and values; true/false are 1/0.
bool parseSet(const std::string& text, pl::UniformSetting& s) {
  size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    return usageError("--set takes NAME=V[,V...], like --set uTint=1,0.5,0 (got '" + text + "')");
  s.name = text.substr(0, eq);
  s.argument = "--set " + text;
  std::string_view rest = std::string_view(text).substr(eq + 1);
  while (true) {
    size_t comma = rest.find(',');
    std::string_view item = rest.substr(0, comma);
    double v = 0;
    if (item == "true" || item == "false") v = item == "true" ? 1 : 0;
    else if (!parseNumber(item, v)) return usageError("--set " + s.name + ": '" + std::string(item) + "' is not a number");
    s.values.push_back(v);
    s.allIntegers = s.allIntegers && v == double(int64_t(v));
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  return true;
}

bool parseSize(const std::string& text, RenderArgs& a) {
  size_t x = text.find_first_of("xX");
  double w = 0, h = 0;
  if (x == std::string::npos || !parseNumber(text.substr(0, x), w) || !parseNumber(text.substr(x + 1), h) ||
      w != double(int64_t(w)) || h != double(int64_t(h)))
    return usageError("--size takes WIDTHxHEIGHT in pixels, like --size 800x600 (got '" + text + "')");
  if (w < 1 || h < 1 || w > 16384 || h > 16384)
    return usageError("--size " + text + ": each side must be 1 to 16384 pixels");
  a.size = std::pair{uint32_t(w), uint32_t(h)};
  return true;
}

bool parseMouse(const std::string& text, RenderArgs& a) {
  size_t comma = text.find(',');
  double x = 0, y = 0;
  if (comma == std::string::npos || !parseNumber(text.substr(0, comma), x) || !parseNumber(text.substr(comma + 1), y))
    return usageError("--mouse takes X,Y in pixels, like --mouse 400,300 (got '" + text + "')");
  a.mouse = glm::vec2(float(x), float(y));
  return true;
}

// One option that takes a value ("--size 800x600" or "--size=800x600").
bool parseValueOption(const std::string& name, const std::string& value, RenderArgs& a) {
  double n = 0;
  if (name == "-o" || name == "--output") a.output = value;
  else if (name == "--mesh") a.meshName = value;
  else if (name == "--size") return parseSize(value, a);
  else if (name == "--mouse") return parseMouse(value, a);
  else if (name == "--dump-depth") a.depthPath = value;
  else if (name == "--dump-wireframe") a.wireframePath = value;
  else if (name == "--dump-overdraw") a.overdrawPath = value;
  else if (name == "--set") return a.sets.emplace_back(), parseSet(value, a.sets.back());
  else if (name == "--texture") a.textureArgs.push_back(value);
  else if (name == "--filter") a.filter = value;
  else if (name == "--wrap") a.wrap = value;
  else if (name == "--time") {
    if (!parseNumber(value, n)) return usageError("--time takes seconds, like --time 1.5");
    a.time = float(n);
  } else if (name == "--threads") {
    if (!parseNumber(value, n) || n < 1 || n > 256 || n != double(int(n)))
      return usageError("--threads takes a whole number from 1 to 256");
    a.threads = unsigned(n);
  }
  return true;
}

bool isImageFile(const std::string& path) {
  std::string lower = path;
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  return lower.ends_with(".png") || lower.ends_with(".jpg") || lower.ends_with(".jpeg");
}

bool parseArgs(const Args& args, RenderArgs& a) {
  static const char* kValued[] = {"-o", "--output", "--mesh", "--size", "--set", "--time", "--mouse", "--threads",
                                  "--dump-depth", "--dump-wireframe", "--dump-overdraw", "--texture", "--filter", "--wrap"};
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") a.help = true;
    else if (arg == "--optimize") a.optimize = true;
    else if (arg == "--list-uniforms") a.listUniforms = true;
    else if (arg.starts_with("-") && arg != "-") {
      std::string name = arg.substr(0, arg.find('=')), value;
      bool known = false;
      for (const char* k : kValued) known = known || name == k;
      if (!known) return usageError("unknown option '" + arg + "'");
      if (name.size() < arg.size()) value = arg.substr(name.size() + 1);
      else if (i + 1 < args.size()) value = args[++i];
      else return usageError(name + " needs a value");
      if (!parseValueOption(name, value, a)) return false;
    } else if (isImageFile(arg)) {
      a.images.push_back(arg);
    } else if (arg.ends_with(".obj") || arg.ends_with(".OBJ")) {  // glslViewer: the model is positional
      if (!a.meshName.empty()) return usageError("give one mesh (--mesh or a FILE.obj), not two");
      a.meshName = arg;
    } else {
      a.files.push_back(arg);
    }
  }
  if (a.files.size() > 2) return usageError("give at most two shader files (vertex, then fragment), or one scene file");
  return true;
}

// One --texture option word: a filter, a wrap mode, srgb, or border=R:G:B:A.
bool applyTextureOption(const std::string& word, pl::TextureOptions& o, const std::string& argument) {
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
        return usageError(argument + ": border takes R:G:B:A, like border=1:0:0:1");
      o.borderColor[c] = float(v);
      rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
    }
  } else {
    return usageError(argument + ": '" + word + "' is not a filter (" + pl::kTextureFilterNames + "), a wrap mode (" +
                      pl::kTextureWrapNames + "), srgb or border=R:G:B:A");
  }
  return true;
}

// --texture NAME=IMAGE[,OPTION...] and the positional images (u_tex0.., iChannel0..3), with
// the --filter and --wrap defaults applied first.
bool buildTextureSpecs(const RenderArgs& a, std::vector<pl::TextureSpec>& out) {
  pl::TextureOptions defaults;
  if (a.filter && !pl::parseTextureFilter(*a.filter)) return usageError("--filter takes one of: " + std::string(pl::kTextureFilterNames));
  if (a.filter) std::tie(defaults.minFilter, defaults.magFilter) = *pl::parseTextureFilter(*a.filter);
  if (a.wrap && !pl::parseTextureWrap(*a.wrap)) return usageError("--wrap takes one of: " + std::string(pl::kTextureWrapNames));
  if (a.wrap) defaults.wrap = *pl::parseTextureWrap(*a.wrap);
  for (size_t i = 0; i < a.images.size(); ++i)
    for (std::string name : {"u_tex" + std::to_string(i), i < 4 ? "iChannel" + std::to_string(i) : std::string()}) {
      if (name.empty()) continue;
      pl::TextureSpec spec{name, a.images[i], defaults, true, "", 0, 0, a.images[i]};
      out.push_back(spec);
    }
  for (const std::string& text : a.textureArgs) {
    const std::string argument = "--texture " + text;
    size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
      return usageError("--texture takes NAME=IMAGE[,OPTION...], like --texture uTex=brick.png,nearest (got '" + text + "')");
    pl::TextureSpec spec{text.substr(0, eq), "", defaults, false, "", 0, 0, argument};
    std::string rest = text.substr(eq + 1);
    size_t comma = rest.find(',');
    spec.source = rest.substr(0, comma);
    while (comma != std::string::npos) {
      rest = rest.substr(comma + 1);
      comma = rest.find(',');
      if (!applyTextureOption(rest.substr(0, comma), spec.options, argument)) return false;
    }
    out.push_back(spec);
  }
  return true;
}

}  // namespace

namespace {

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

// The scene the files name, with the command line's size, time and mouse applied.
std::optional<pl::Scene> buildScene(const RenderArgs& a) {
  std::optional<pl::MeshSpec> mesh = pl::meshSpecFromName(a.meshName.empty() ? "sphere" : a.meshName);
  if (!mesh) return usageError("--mesh takes sphere, cube, torus, plane or a FILE.obj (got '" + a.meshName + "')"), std::nullopt;
  pl::Scene scene;
  if (a.files.empty()) {
    scene = a.size ? pl::makeDemoScene(a.size->first, a.size->second) : pl::makeDemoScene();
    if (!a.meshName.empty())
      for (pl::SceneObject& o : scene.objects) o.mesh = *mesh;
  } else if (a.files.size() == 1 && isSceneFile(a.files[0])) {
    if (!a.meshName.empty()) return usageError("--mesh is for VERT FRAG; a scene file names each object's mesh"), std::nullopt;
    try {
      scene = pl::loadSceneFile(a.files[0]);
    } catch (const pl::SceneError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return std::nullopt;
    }
  } else if (a.files.size() == 1) {
    if (fe::stageFromPath(a.files[0]) == fe::ShaderStage::Vertex)
      return usageError("'" + a.files[0] + "' is a vertex shader; give a fragment shader too (VERT FRAG)"), std::nullopt;
    scene = pl::makeFragmentOnlyScene(a.files[0]);
  } else {
    if (fe::stageFromPath(a.files[0]) == fe::ShaderStage::Fragment &&
        fe::stageFromPath(a.files[1]) == fe::ShaderStage::Vertex)
      return usageError("give the vertex shader first: pipette render " + a.files[1] + " " + a.files[0]), std::nullopt;
    scene = pl::makeShaderPairScene(a.files[0], a.files[1], *mesh);
  }
  if (a.size && !a.files.empty()) scene.width = a.size->first, scene.height = a.size->second;
  if (a.time) scene.time = *a.time;
  if (a.mouse) scene.mouse = *a.mouse;
  return scene;
}

bool writeImages(const RenderArgs& a, const std::string& output, const pl::SceneImages& images, double seconds) {
  try {
    pl::writePng(output, images.image->colorTarget(0));
    std::printf("wrote %s (%ux%u; %llu triangles, %llu fragments shaded, %.2f s)\n", output.c_str(),
                images.image->width(), images.image->height(), (unsigned long long)images.stats.trianglesRasterized,
                (unsigned long long)images.stats.fragmentsShaded, seconds);
    if (a.files.empty())
      std::printf("  the same sphere shaded flat (one colour per triangle), Gouraud (lighting per vertex) and Phong\n"
                  "  (lighting per pixel), with shaders/examples/{flat,gouraud,phong}.{vert,frag}\n");
    if (!a.depthPath.empty()) {
      pl::writeDepthPng(a.depthPath, images.image->depthBuffer(), 1.0f);
      std::printf("wrote %s (depth: near bright, far dark, background black)\n", a.depthPath.c_str());
    }
    if (!a.wireframePath.empty()) {
      pl::writePng(a.wireframePath, images.wireframe->colorTarget(0));
      std::printf("wrote %s (triangle edges over the image)\n", a.wireframePath.c_str());
    }
    if (!a.overdrawPath.empty()) {
      pl::writePng(a.overdrawPath, pl::overdrawImage(images.overdraw, images.image->width(), images.image->height()));
      std::printf("wrote %s (fragments shaded per pixel)\n", a.overdrawPath.c_str());
    }
  } catch (const pl::ImageIoError& e) {
    std::fprintf(stderr, "pipette render: %s\n", e.what());
    return false;
  }
  return true;
}

}  // namespace

int runRender(const Args& args) {
  RenderArgs a;
  if (!parseArgs(args, a)) return 2;
  if (a.help) return std::printf("%s", kUsage), 0;
  if (a.listUniforms) return listUniforms(), 0;
  std::optional<pl::Scene> scene = buildScene(a);
  if (!scene) return 1;
  pl::SceneRenderOptions options;
  options.threads = a.threads;
  options.optimize = a.optimize;
  options.overrides = a.sets;
  if (!buildTextureSpecs(a, options.textures)) return 2;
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
  std::string output = !a.output.empty() ? a.output : a.files.empty() ? "pipette-demo.png" : "pipette-render.png";
  return writeImages(a, output, images, seconds) ? 0 : 1;
}

}  // namespace pipette::cli
