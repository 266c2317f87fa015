// The options `pipette render` and `pipette debug` share (render_options.hpp): their CLI11
// declarations, their checking, and the Scene and SceneRenderOptions they make.
#include "pipeline/cli/render_options.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <tuple>

#include "frontend/closest_name.hpp"
#include "frontend/shader_source.hpp"
#include "frontend/stage_from_text.hpp"
#include "pipeline/cli/commands.hpp"
#include "pipeline/image_limits.hpp"
#include "pipeline/scene/demo.hpp"
#include "pipeline/scene/scene_file.hpp"
#include "pipeline/scene/scene_presets.hpp"

namespace pipette::cli {

namespace fe = pipette::frontend;
namespace pl = pipette::pipeline;

namespace {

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

// "uMyMVP=uModelViewProjection": a name pipette does not know, given a built-in's value.
pl::UniformBind parseBind(const std::string& text) {
  size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw UsageError("--bind takes NAME=BUILTIN, like --bind uMyMVP=uModelViewProjection (got '" + text + "')");
  pl::UniformBind b{text.substr(0, eq), text.substr(eq + 1), "--bind " + text};
  if (!pl::builtinUniformValue(b.builtin, pl::FrameUniforms{})) {
    std::string closest = fe::closestName(b.builtin, pl::builtinUniformNames());
    throw UsageError("--bind " + text + ": '" + b.builtin + "' is not a value pipette render feeds" +
                     (closest.empty() ? "" : "; did you mean '" + closest + "'?") +
                     " (`pipette render --list-uniforms` lists them)");
  }
  return b;
}

// A shader file's stage from its extension, else from what its code uses (a .glsl file); a file
// that cannot be read says nothing here (reading it later reports that).
std::optional<fe::ShaderStage> stageOfFile(const std::string& path) {
  if (auto s = fe::stageFromPath(path)) return s;
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return fe::stageFromText(text.str());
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

}  // namespace

bool isImageFile(const std::string& path) {
  std::string lower = path;
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  return lower.ends_with(".png") || lower.ends_with(".jpg") || lower.ends_with(".jpeg");
}

bool isSceneFile(const std::string& path) { return path.ends_with(".toml"); }

// The values of the options, and the positional files sorted: images bind samplers in order,
// a .obj is the mesh (glslViewer's convention), the rest are shaders or a scene file.
void checkRenderInputs(RenderInputs& a) {
  for (const std::string& text : a.setTexts) a.sets.push_back(parseSet(text));
  for (const std::string& text : a.bindTexts) a.binds.push_back(parseBind(text));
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
    throw UsageError(a.images[0] + ": an image binds a sampler of the shaders; give the shaders first (pipette " +
                     a.command + " SHADER.frag " + a.images[0] + ")");
}

// --texture NAME=IMAGE[,OPTION...] and the positional images (u_tex0.., iChannel0..3), with
// the --filter and --wrap defaults applied first.
std::vector<pl::TextureSpec> buildTextureSpecs(const RenderInputs& a) {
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

// The scene the files name, with the command line's size, time and mouse applied; nothing
// (the message printed) when a scene file is wrong.
std::optional<pl::Scene> buildScene(const RenderInputs& a, std::string* error) {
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
      if (error) *error = e.what();
      else std::fprintf(stderr, "%s\n", e.what());
      return std::nullopt;
    }
  } else if (a.files.size() == 1) {
    if (stageOfFile(a.files[0]) == fe::ShaderStage::Vertex)
      throw UsageError("'" + a.files[0] + "' is a vertex shader; give a fragment shader too (VERT FRAG)");
    scene = pl::makeFragmentOnlyScene(a.files[0]);
  } else {
    if (stageOfFile(a.files[0]) == fe::ShaderStage::Fragment && stageOfFile(a.files[1]) == fe::ShaderStage::Vertex)
      throw UsageError("give the vertex shader first: pipette " + a.command + " " + a.files[1] + " " + a.files[0]);
    scene = pl::makeShaderPairScene(a.files[0], a.files[1], *mesh);
  }
  if (a.size && !a.files.empty()) scene.width = a.size->first, scene.height = a.size->second;
  if (a.time) scene.time = *a.time;
  if (a.mouse) scene.mouse = *a.mouse;
  return scene;
}

pl::SceneRenderOptions renderOptionsFor(const RenderInputs& a) {
  pl::SceneRenderOptions options;
  options.textures = buildTextureSpecs(a);
  options.threads = a.threads;
  options.overrides = a.sets;
  options.binds = a.binds;
  return options;
}

void addRenderFileOption(CLI::App& c, RenderInputs& a) {
  c.add_option("FILE", a.positional, "shaders or a scene file, then images and an .obj mesh")->type_name("");
}

void addRenderInputOptions(CLI::App& command, RenderInputs& inputs) {
  CLI::App* c = &command;
  RenderInputs* a = &inputs;
  c->add_option("--mesh", a->meshName, "sphere (default), cube, torus, plane, or FILE.obj")->type_name("M");
  c->add_option("--size", a->sizeText, "image size in pixels (default 800x600; the demo 1200x400)")->type_name("WxH");
  c->add_option("--set", a->setTexts, "set a uniform (repeatable; matrices column by column; true/false)")
      ->type_name("NAME=V[,V...]")
      ->allow_extra_args(false);
  c->add_option("--bind", a->bindTexts,
                "give uniform NAME the value pipette feeds BUILTIN (repeatable), like\n--bind uMyMVP=uModelViewProjection "
                "(--list-uniforms lists the built-ins)")
      ->type_name("NAME=BUILTIN")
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
}

}  // namespace pipette::cli
