// The scene file reader: one function per table ([output], [camera], [[lights]], [uniforms],
// [[objects]]), each checking that it knows every key, so a typo ("colour", "fragmnet") is an
// error at its line instead of a silently ignored setting.
#include "pipeline/scene/scene_file.hpp"

#include "pipeline/assets/procedural_textures.hpp"
#include "pipeline/image_limits.hpp"
#include "pipeline/scene/toml_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <toml++/toml.h>

namespace pipette::pipeline {

SceneError::SceneError(const std::string& file, int line, int column, const std::string& message)
    : std::runtime_error(file + ":" + (line > 0 ? std::to_string(line) + ":" : "") +
                         (line > 0 && column > 0 ? std::to_string(column) + ":" : "") + " error: " + message),
      file_(file), line_(line), column_(column), message_(message) {}

namespace {

class Reader : public TomlReader<SceneError> {
 public:
  using TomlReader::TomlReader;

  double number(const toml::node& n, const std::string& what) const {
    if (auto v = n.value<double>(); v && (n.is_integer() || n.is_floating_point())) {
      // TOML has nan and inf; no scene value means either, and a float must hold it.
      if (!std::isfinite(float(*v))) fail(n, what + " must be a finite number (not nan, inf, or beyond a float's range)");
      return *v;
    }
    fail(n, what + " must be a number");
  }

  float positive(const toml::node& n, const std::string& what) const {
    double v = number(n, what);
    if (!(v > 0)) fail(n, what + " must be greater than 0");
    return float(v);
  }

  // [x, y, z] with `min`..`max` numbers.
  std::vector<float> numbers(const toml::node& n, const std::string& what, size_t min, size_t max) const {
    const toml::array* a = n.as_array();
    if (!a || a->size() < min || a->size() > max)
      fail(n, what + " must be an array of " + (min == max ? std::to_string(min) : std::to_string(min) + " to " + std::to_string(max)) +
                  " numbers, like [" + (min == 2 ? "800, 600" : "0.5, 0.5, 0.5") + "]");
    std::vector<float> out;
    for (const toml::node& e : *a) out.push_back(float(number(e, "each element of " + what)));
    return out;
  }

  glm::vec3 vec3(const toml::node& n, const std::string& what) const {
    std::vector<float> v = numbers(n, what, 3, 3);
    return {v[0], v[1], v[2]};
  }

  // A number for all three components, or [x, y, z].
  glm::vec3 scalarOrVec3(const toml::node& n, const std::string& what) const {
    if (n.is_number()) return glm::vec3(float(number(n, what)));
    return vec3(n, what);
  }

  glm::vec4 colour(const toml::node& n, const std::string& what) const {
    std::vector<float> v = numbers(n, what, 3, 4);
    return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
  }

  // Relative to the scene file's directory, as written otherwise.
  std::string resolvePath(const std::string& p) const {
    std::filesystem::path path(p);
    if (path.is_absolute() || directory().empty()) return p;
    return (directory() / path).lexically_normal().string();
  }
};

void flattenUniform(const Reader& r, const toml::node& n, UniformSetting& s, const std::string& what) {
  if (const toml::array* a = n.as_array()) {
    for (const toml::node& e : *a) flattenUniform(r, e, s, what);
  } else if (n.is_boolean()) {
    s.values.push_back(*n.value<bool>() ? 1.0 : 0.0);
  } else if (n.is_integer()) {
    s.values.push_back(double(*n.value<int64_t>()));
  } else if (n.is_floating_point()) {
    double v = *n.value<double>();
    if (!std::isfinite(float(v))) r.fail(n, what + " must be finite (not nan, inf, or beyond a float's range)");
    s.values.push_back(v);
    s.allIntegers = s.allIntegers && v == std::floor(v);  // 2.0 may set an int
  } else {
    r.fail(n, what + " must be a number, true/false, or an array of them (matrices column by column)");
  }
}

// Dotted keys (light.color = ...) arrive as nested tables: their names are joined back.
void readUniformTable(const Reader& r, const toml::table& t, const std::string& prefix, std::vector<UniformSetting>& out) {
  for (auto&& [key, value] : t) {
    if (const toml::table* inner = value.as_table()) {
      readUniformTable(r, *inner, prefix + std::string(key.str()) + ".", out);
      continue;
    }
    UniformSetting s;
    s.name = prefix + std::string(key.str());
    s.file = r.path();
    s.line = int(value.source().begin.line);
    s.column = int(value.source().begin.column);
    flattenUniform(r, value, s, "uniform '" + s.name + "'");
    if (s.values.empty()) r.fail(value, "uniform '" + s.name + "' has no values");
    out.push_back(std::move(s));
  }
}

std::vector<UniformSetting> readUniforms(const Reader& r, const toml::node& n, const std::string& where) {
  const toml::table* t = n.as_table();
  if (!t) r.fail(n, where + " must be a table of name = value");
  std::vector<UniformSetting> out;
  readUniformTable(r, *t, "", out);
  return out;
}

// One texture: `uTex = "brick.png"`, or a table `uTex = { file = "brick.png", filter =
// "nearest", wrap = "clamp_to_edge", srgb = true, border = [1, 0, 0, 1] }`.
TextureSpec readTexture(const Reader& r, const std::string& sampler, const toml::node& n, const std::string& where) {
  TextureSpec spec;
  spec.sampler = sampler;
  spec.file = r.path();
  spec.line = int(n.source().begin.line);
  spec.column = int(n.source().begin.column);
  auto source = [&](const toml::node& v) {
    std::string s = r.string(v, "texture " + sampler);
    return isNamedImage(s) ? s : r.resolvePath(s);
  };
  if (n.is_string()) return spec.source = source(n), spec;
  const toml::table* t = n.as_table();
  if (!t) r.fail(n, "texture " + sampler + " must be a file name in quotes or a table { file = \"...\", filter = ... }");
  r.checkKeys(*t, {"file", "filter", "wrap", "srgb", "border"}, where + "." + sampler);
  const toml::node* file = t->get("file");
  if (!file) r.fail(n, "texture " + sampler + " needs file = \"image.png\" (or \"checkerboard\", \"rgbw\", \"uv\")");
  spec.source = source(*file);
  if (const toml::node* v = t->get("filter")) {
    auto f = parseTextureFilter(r.string(*v, "filter"));
    if (!f) r.fail(*v, "filter '" + r.string(*v, "filter") + "' is not one of: " + kTextureFilterNames);
    spec.options.minFilter = f->first, spec.options.magFilter = f->second;
  }
  if (const toml::node* v = t->get("wrap")) {
    auto w = parseTextureWrap(r.string(*v, "wrap"));
    if (!w) r.fail(*v, "wrap '" + r.string(*v, "wrap") + "' is not one of: " + kTextureWrapNames);
    spec.options.wrap = *w;
  }
  if (const toml::node* v = t->get("srgb")) spec.options.srgb = r.boolean(*v, "srgb");
  if (const toml::node* v = t->get("border")) spec.options.borderColor = r.colour(*v, "border");
  return spec;
}

std::vector<TextureSpec> readTextures(const Reader& r, const toml::node& n, const std::string& where) {
  const toml::table* t = n.as_table();
  if (!t) r.fail(n, std::string(where) + " must be a table of sampler = \"image.png\" lines");
  std::vector<TextureSpec> out;
  for (auto&& [key, value] : *t) out.push_back(readTexture(r, std::string(key.str()), value, where));
  return out;
}

void readOutput(const Reader& r, const toml::table& t, Scene& scene) {
  r.checkKeys(t, {"size", "background"}, "[output]");
  if (const toml::node* n = t.get("size")) {
    std::vector<float> v = r.numbers(*n, "size", 2, 2);
    if (v[0] < 1 || v[1] < 1 || v[0] > 16384 || v[1] > 16384 || v[0] != float(int(v[0])) || v[1] != float(int(v[1])))
      r.fail(*n, "size must be two whole numbers of pixels between 1 and 16384, like [800, 600]");
    if (std::optional<std::string> problem = imageSizeProblem(uint64_t(v[0]), uint64_t(v[1])))
      r.fail(*n, "size " + *problem);
    scene.width = uint32_t(v[0]), scene.height = uint32_t(v[1]);
  }
  if (const toml::node* n = t.get("background")) scene.background = r.colour(*n, "background");
}

void readCamera(const Reader& r, const toml::table& t, Camera& c) {
  r.checkKeys(t, {"position", "target", "up", "fov", "near", "far"}, "[camera]");
  if (const toml::node* n = t.get("position")) c.position = r.vec3(*n, "camera position");
  if (const toml::node* n = t.get("target")) c.target = r.vec3(*n, "camera target");
  if (const toml::node* n = t.get("up")) c.up = r.vec3(*n, "camera up");
  if (const toml::node* n = t.get("fov")) {
    c.fovYDegrees = r.positive(*n, "fov");
    if (c.fovYDegrees >= 180) r.fail(*n, "fov is the vertical field of view in degrees, below 180");
  }
  if (const toml::node* n = t.get("near")) c.nearPlane = r.positive(*n, "near");
  if (const toml::node* n = t.get("far")) c.farPlane = r.positive(*n, "far");
  if (c.farPlane <= c.nearPlane) r.fail(t, "camera far must be greater than near");
  if (c.position == c.target) r.fail(t, "camera position and target are the same point");
}

Light readLight(const Reader& r, const toml::table& t) {
  r.checkKeys(t, {"direction", "position", "color"}, "[[lights]]");
  Light l;
  const toml::node* direction = t.get("direction");
  const toml::node* position = t.get("position");
  if (direction && position) r.fail(*position, "a light has a direction (directional) or a position (point light), not both");
  if (direction) l.direction = r.vec3(*direction, "light direction");
  if (direction && l.direction == glm::vec3(0)) r.fail(*direction, "light direction must not be [0, 0, 0]");
  if (position) l.kind = LightKind::Point, l.position = r.vec3(*position, "light position");
  if (const toml::node* n = t.get("color")) l.color = r.vec3(*n, "light color");
  return l;
}

template <class E>
E choose(const Reader& r, const toml::node& n, const std::string& what,
         std::initializer_list<std::pair<std::string_view, E>> options) {
  std::string value = r.string(n, what), list;
  for (const auto& [name, e] : options) {
    if (value == name) return e;
    list += (list.empty() ? "" : ", ") + std::string(name);
  }
  r.fail(n, what + " '" + value + "' is not one of: " + list);
}

BlendFactor blendFactor(const Reader& r, const toml::node& n, const std::string& what) {
  using F = BlendFactor;
  return choose<F>(r, n, what,
                   {{"zero", F::Zero}, {"one", F::One}, {"src_color", F::SrcColor},
                    {"one_minus_src_color", F::OneMinusSrcColor}, {"dst_color", F::DstColor},
                    {"one_minus_dst_color", F::OneMinusDstColor}, {"src_alpha", F::SrcAlpha},
                    {"one_minus_src_alpha", F::OneMinusSrcAlpha}, {"dst_alpha", F::DstAlpha},
                    {"one_minus_dst_alpha", F::OneMinusDstAlpha}, {"constant_color", F::ConstantColor},
                    {"one_minus_constant_color", F::OneMinusConstantColor}, {"constant_alpha", F::ConstantAlpha},
                    {"one_minus_constant_alpha", F::OneMinusConstantAlpha}, {"src_alpha_saturate", F::SrcAlphaSaturate}});
}

BlendEquation blendEquation(const Reader& r, const toml::node& n, const std::string& what) {
  using E = BlendEquation;
  return choose<E>(r, n, what, {{"add", E::Add}, {"subtract", E::Subtract}, {"reverse_subtract", E::ReverseSubtract},
                                {"min", E::Min}, {"max", E::Max}});
}

// blend = "alpha" (a preset) or blend = { src = "...", dst = "...", equation = "..." } (and
// src_alpha, dst_alpha, alpha_equation when alpha blends differently from colour).
BlendState readBlend(const Reader& r, const toml::node& n) {
  using F = BlendFactor;
  BlendState b;
  if (n.is_string()) {
    struct Preset { F src, dst; };
    std::optional<Preset> p = choose<std::optional<Preset>>(
        r, n, "blend",
        {{"none", std::nullopt}, {"alpha", Preset{F::SrcAlpha, F::OneMinusSrcAlpha}}, {"additive", Preset{F::One, F::One}},
         {"premultiplied", Preset{F::One, F::OneMinusSrcAlpha}}, {"multiply", Preset{F::DstColor, F::Zero}}});
    if (!p) return b;
    b.enable = true;
    b.srcRgb = b.srcAlpha = p->src;
    b.dstRgb = b.dstAlpha = p->dst;
    return b;
  }
  const toml::table* t = n.as_table();
  if (!t) r.fail(n, "blend must be a preset (\"none\", \"alpha\", \"additive\", \"premultiplied\", \"multiply\") "
                    "or a table like { src = \"src_alpha\", dst = \"one_minus_src_alpha\" }");
  r.checkKeys(*t, {"src", "dst", "equation", "src_alpha", "dst_alpha", "alpha_equation"}, "blend");
  b.enable = true;
  if (const toml::node* e = t->get("src")) b.srcRgb = b.srcAlpha = blendFactor(r, *e, "blend src");
  if (const toml::node* e = t->get("dst")) b.dstRgb = b.dstAlpha = blendFactor(r, *e, "blend dst");
  if (const toml::node* e = t->get("equation")) b.rgbEquation = b.alphaEquation = blendEquation(r, *e, "blend equation");
  if (const toml::node* e = t->get("src_alpha")) b.srcAlpha = blendFactor(r, *e, "blend src_alpha");
  if (const toml::node* e = t->get("dst_alpha")) b.dstAlpha = blendFactor(r, *e, "blend dst_alpha");
  if (const toml::node* e = t->get("alpha_equation")) b.alphaEquation = blendEquation(r, *e, "blend alpha_equation");
  return b;
}

void readObjectState(const Reader& r, const toml::table& t, SceneObject& o) {
  using C = CompareFunc;
  if (const toml::node* n = t.get("depth_test")) o.depth.testEnable = r.boolean(*n, "depth_test");
  if (const toml::node* n = t.get("depth_write")) o.depth.writeMask = r.boolean(*n, "depth_write");
  if (const toml::node* n = t.get("depth_func"))
    o.depth.func = choose<C>(r, *n, "depth_func",
                             {{"never", C::Never}, {"less", C::Less}, {"equal", C::Equal}, {"less_equal", C::LessEqual},
                              {"greater", C::Greater}, {"not_equal", C::NotEqual}, {"greater_equal", C::GreaterEqual},
                              {"always", C::Always}});
  if (const toml::node* n = t.get("cull"))
    o.raster.cullMode = choose<CullMode>(r, *n, "cull", {{"none", CullMode::None}, {"back", CullMode::Back},
                                                          {"front", CullMode::Front}, {"both", CullMode::FrontAndBack}});
  if (const toml::node* n = t.get("front_face"))
    o.raster.frontFace = choose<FrontFace>(r, *n, "front_face", {{"ccw", FrontFace::CounterClockwise},
                                                                  {"cw", FrontFace::Clockwise}});
  if (const toml::node* n = t.get("blend")) o.blend = readBlend(r, *n);
}

void readObjectMesh(const Reader& r, const toml::table& t, SceneObject& o) {
  if (const toml::node* n = t.get("mesh")) {
    std::string mesh = r.string(*n, "mesh");
    bool shape = mesh == "sphere" || mesh == "cube" || mesh == "torus" || mesh == "plane" || mesh == "fullscreen";
    if (!shape && !mesh.ends_with(".obj") && !mesh.ends_with(".OBJ"))
      r.fail(*n, "mesh '" + mesh + "' is not sphere, cube, torus, plane, fullscreen or a file ending in .obj");
    o.mesh.shape = shape ? mesh : "obj";
    if (!shape) o.mesh.objPath = r.resolvePath(mesh);
  }
  if (const toml::node* n = t.get("detail")) {
    double d = r.number(*n, "detail");
    if (d < 3 || d > 1024 || d != double(int(d))) r.fail(*n, "detail must be a whole number from 3 to 1024");
    o.mesh.detail = uint32_t(d);
  }
  if (const toml::node* n = t.get("fit")) o.mesh.fit = r.boolean(*n, "fit");
}

void readObjectPlacement(const Reader& r, const toml::table& t, SceneObject& o) {
  if (const toml::node* n = t.get("translate")) o.transform.translate = r.vec3(*n, "translate");
  if (const toml::node* n = t.get("rotate")) o.transform.rotateDegrees = r.vec3(*n, "rotate");
  if (const toml::node* n = t.get("scale")) o.transform.scale = r.scalarOrVec3(*n, "scale");
  if (const toml::node* n = t.get("viewport")) {
    std::vector<float> v = r.numbers(*n, "viewport", 4, 4);
    if (v[2] <= 0 || v[3] <= 0) r.fail(*n, "viewport is [x, y, width, height] with a positive width and height");
    o.viewport = Viewport{v[0], v[1], v[2], v[3]};
  }
}

SceneObject readObject(const Reader& r, const toml::table& t, size_t index) {
  r.checkKeys(t, {"name", "mesh", "detail", "fit", "vertex", "fragment", "color", "shininess", "translate", "rotate",
                  "scale", "viewport", "label", "uniforms", "textures", "depth_test", "depth_func", "depth_write",
                  "cull", "front_face", "blend"},
              "[[objects]]");
  SceneObject o;
  o.file = r.path();
  o.line = int(t.source().begin.line);
  o.name = t.get("name") ? r.string(*t.get("name"), "name") : "object " + std::to_string(index + 1);
  readObjectMesh(r, t, o);
  if (o.mesh.shape == "fullscreen") o.depth.testEnable = false, o.depth.writeMask = false, o.color = std::nullopt;
  if (const toml::node* n = t.get("vertex")) o.vertex.path = r.resolvePath(r.string(*n, "vertex"));
  if (const toml::node* n = t.get("fragment")) o.fragment.path = r.resolvePath(r.string(*n, "fragment"));
  if (o.fragment.empty()) r.fail(t, "object '" + o.name + "' needs fragment = \"file.frag\"");
  if (o.vertex.empty() && o.mesh.shape != "fullscreen")
    r.fail(t, "object '" + o.name + "' needs vertex = \"file.vert\" (only mesh = \"fullscreen\" can do without)");
  if (const toml::node* n = t.get("color")) {
    if (n->is_string() && r.string(*n, "color") == "mesh") o.color = std::nullopt;
    else if (n->is_string()) r.fail(*n, "color is [r, g, b], or \"mesh\" to keep the mesh's vertex colours");
    else o.color = r.vec3(*n, "color");
  }
  if (const toml::node* n = t.get("shininess")) o.shininess = r.positive(*n, "shininess");
  if (const toml::node* n = t.get("label")) o.label = r.string(*n, "label");
  if (const toml::node* n = t.get("uniforms")) o.uniforms = readUniforms(r, *n, "[objects.uniforms]");
  if (const toml::node* n = t.get("textures")) o.textures = readTextures(r, *n, "[objects.textures]");
  readObjectPlacement(r, t, o);
  readObjectState(r, t, o);
  return o;
}


void readTop(const Reader& r, const toml::table& root, Scene& scene) {
  r.checkKeys(root, {"output", "camera", "lights", "ambient", "time", "frame", "mouse", "uniforms", "textures", "objects"},
              "the scene file");
  if (const toml::table* t = root["output"].as_table()) readOutput(r, *t, scene);
  else if (const toml::node* n = root.get("output")) r.fail(*n, "output must be a table: [output]");
  if (const toml::table* t = root["camera"].as_table()) readCamera(r, *t, scene.camera);
  else if (const toml::node* n = root.get("camera")) r.fail(*n, "camera must be a table: [camera]");
  if (const toml::node* n = root.get("lights")) {
    const toml::array* a = n->as_array();
    if (!a || !a->is_array_of_tables()) r.fail(*n, "lights must be written as [[lights]] tables");
    scene.lights.clear();
    for (const toml::node& e : *a) scene.lights.push_back(readLight(r, *e.as_table()));
  }
  if (const toml::node* n = root.get("ambient")) scene.ambient = r.scalarOrVec3(*n, "ambient");
  if (const toml::node* n = root.get("time")) scene.time = float(r.number(*n, "time"));
  if (const toml::node* n = root.get("frame")) scene.frame = int32_t(r.number(*n, "frame"));
  if (const toml::node* n = root.get("mouse")) {
    std::vector<float> v = r.numbers(*n, "mouse", 2, 2);
    scene.mouse = glm::vec2(v[0], v[1]);
  }
  if (const toml::node* n = root.get("uniforms")) scene.uniforms = readUniforms(r, *n, "[uniforms]");
  if (const toml::node* n = root.get("textures")) scene.textures = readTextures(r, *n, "[textures]");
}

}  // namespace

Scene parseScene(std::string_view text, const std::string& path) {
  toml::table root = Reader::parse(text, path);
  Reader r(path);
  Scene scene;
  scene.path = path;
  readTop(r, root, scene);
  const toml::node* objects = root.get("objects");
  if (!objects) throw SceneError(path, 0, 0, "the scene has no objects; add at least one [[objects]] table");
  const toml::array* a = objects->as_array();
  if (!a || !a->is_array_of_tables()) r.fail(*objects, "objects must be written as [[objects]] tables");
  for (size_t i = 0; i < a->size(); ++i) scene.objects.push_back(readObject(r, *a->get(i)->as_table(), i));
  return scene;
}

Scene loadSceneFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, 0, 0, "cannot read the scene file (does it exist, and may you read it?)");
  std::stringstream text;
  text << in.rdbuf();
  return parseScene(text.str(), path);
}

}  // namespace pipette::pipeline
