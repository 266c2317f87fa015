// SceneRenderer: per object, shaders -> program -> mesh -> attributes -> uniform blocks ->
// DrawCall; then the draws in scene order into one framebuffer, labels last (they are
// annotations, not geometry). The wireframe view re-draws every object's edges as lines with
// the object's own vertex shader, so it shows what the student's shader did to the mesh.
#include "pipeline/scene/scene_renderer.hpp"

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include <glm/geometric.hpp>

#include "pipeline/scene/attribute_binder.hpp"
#include "pipeline/scene/fullscreen_shader.hpp"
#include "pipeline/scene/label_font.hpp"
#include "pipeline/scene/stage_uniforms.hpp"
#include "pipeline/scene/teaching_views.hpp"

namespace pipette::pipeline {

namespace fe = pipette::frontend;

struct SceneRenderer::Prepared {
  const SceneObject* object = nullptr;
  fe::ShaderSource vertexSource;
  WrappedFragmentShader fragment;
  std::unique_ptr<ShaderProgram> program;
  std::unique_ptr<StageUniforms> vertexUniforms, fragmentUniforms;
  FrameUniforms frame;  // what the built-in values were computed from (--bind reads it too)
  DrawCall call;
  std::set<std::string> boundSamplers;  // display names with a texture
  std::unique_ptr<ShaderProgram> wireProgram;
};

namespace {

bool isFullscreen(const SceneObject& o) { return o.mesh.shape == "fullscreen"; }

// An error in a command-line argument ("--bind x=y: ...").
fe::Diagnostic argumentError(const std::string& argument, const std::string& message) {
  fe::Diagnostic d;
  d.message = argument + ": " + message;
  return d;
}

fe::Diagnostic errorAt(const std::string& file, int line, std::string message) {
  fe::Diagnostic d;
  d.file = file;
  d.line = line;
  d.message = std::move(message);
  return d;
}

std::optional<fe::ShaderSource> readShader(const ShaderRef& ref, fe::ShaderStage stage, const SceneObject& object,
                                           std::vector<fe::Diagnostic>& diagnostics) {
  if (ref.text) return fe::ShaderSource{ref.path, *ref.text, stage};
  std::ifstream in(ref.path, std::ios::binary);
  std::stringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) {
    diagnostics.push_back(errorAt(ref.path, 0, std::string("cannot read the ") + fe::stageName(stage) +
                                                   " shader (does the file exist, and may you read it?)"));
    if (!object.file.empty()) {  // a scene file's object: where the path was written
      fe::Diagnostic note = errorAt(object.file, object.line, "object '" + object.name + "' names it here");
      note.severity = fe::Severity::Note;
      diagnostics.push_back(note);
    }
    return std::nullopt;
  }
  return fe::ShaderSource{ref.path, text.str(), stage};
}

// Recentres an OBJ model on the origin and scales it to fit the unit sphere, so any model
// lands in front of the default camera whatever units it was made in.
void fitToUnitSphere(Mesh& mesh) {
  if (mesh.vertices.empty()) return;
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const MeshVertex& v : mesh.vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
  glm::vec3 centre = (lo + hi) * 0.5f;
  float radius = 0.0f;
  for (const MeshVertex& v : mesh.vertices) radius = std::max(radius, glm::length(v.position - centre));
  float scale = radius > 0.0f ? 1.0f / radius : 1.0f;
  for (MeshVertex& v : mesh.vertices) v.position = (v.position - centre) * scale;
}

FrameUniforms frameFor(const Scene& scene, const SceneObject& o, const Viewport& vp) {
  FrameUniforms f;
  if (!isFullscreen(o)) {  // a full-screen quad is already in clip space: identity matrices
    f.model = o.transform.matrix();
    f.view = scene.camera.viewMatrix();
    f.projection = scene.camera.projectionMatrix(vp.width / std::max(vp.height, 1.0f));
  }
  f.cameraPosition = scene.camera.position;
  f.cameraTarget = scene.camera.target;
  f.nearPlane = scene.camera.nearPlane;
  f.farPlane = scene.camera.farPlane;
  f.lights = scene.lights;
  f.ambient = scene.ambient;
  f.objectColor = o.color.value_or(glm::vec3(1.0f));
  f.shininess = o.shininess;
  f.time = scene.time;
  f.frame = scene.frame;
  f.resolution = {vp.width, vp.height};
  f.mouseGiven = scene.mouse.has_value();
  f.mouse = scene.mouse ? *scene.mouse - glm::vec2(vp.x, vp.y) : f.resolution * 0.5f;
  return f;
}

// The failing shader's line in a runtime error ("shader.frag:12: ...") moved back to the
// student's numbering when pipette wrapped the shader.
std::string mapRuntimeError(const std::string& error, const WrappedFragmentShader& w) {
  if (!w.shadertoy) return error;
  std::string prefix = w.source.path + ":";
  if (!error.starts_with(prefix)) return error;
  size_t end = error.find(':', prefix.size());
  int line = std::atoi(error.c_str() + prefix.size());
  const uint32_t student = line > 0 ? w.source.sourceMap.toStudent(uint32_t(line)) : 0;
  if (student == 0 || end == std::string::npos) return error;
  return prefix + std::to_string(student) + error.substr(end);
}

}  // namespace

Mesh makeSceneMesh(const MeshSpec& spec) {
  const std::string& s = spec.shape;
  uint32_t d = spec.detail;
  if (s == "sphere") return makeUvSphere(d ? d : 32, 2 * (d ? d : 32));
  if (s == "cube") return makeCube(0.7f);
  if (s == "torus") return makeTorus(0.75f, 0.3f, d ? d : 48, d ? std::max(3u, d / 2) : 24);
  if (s == "plane") return makePlane(2.5f, d ? d : 8);
  if (s == "fullscreen") return makeFullscreenQuad();
  Mesh m = loadObj(spec.objPath);
  if (spec.fit) fitToUnitSphere(m);
  return m;
}

SceneRenderer::SceneRenderer(Scene scene, SceneRenderOptions options)
    : scene_(std::move(scene)), options_(std::move(options)) {}
SceneRenderer::~SceneRenderer() = default;

const ShaderProgram& SceneRenderer::programOf(size_t index) const { return *objects_.at(index)->program; }

namespace {

// The program of one object: its two shaders, or for a full-screen object without a vertex
// shader, the generated one (which needs the fragment shader's inputs, so that is compiled
// first). Shadertoy shaders are wrapped, and their diagnostics mapped back.
std::unique_ptr<ShaderProgram> buildObjectProgram(const SceneObject& o, const SceneRenderOptions& options,
                                                  fe::ShaderSource& vertexSource, WrappedFragmentShader& fragment,
                                                  std::vector<fe::Diagnostic>& diagnostics) {
  // Both files are read before giving up, so a student sees every missing file at once.
  std::optional<fe::ShaderSource> vs;
  if (!o.vertex.empty()) vs = readShader(o.vertex, fe::ShaderStage::Vertex, o, diagnostics);
  std::optional<fe::ShaderSource> fs = readShader(o.fragment, fe::ShaderStage::Fragment, o, diagnostics);
  if (!fs || (!o.vertex.empty() && !vs)) return nullptr;
  fe::CompileOptions compileOptions;
  compileOptions.optimize = options.optimize;
  fragment = isFullscreen(o) ? wrapFragmentShader(*fs) : WrappedFragmentShader{*fs, false, 0, 0, fs->text};
  if (o.vertex.empty()) {
    fe::CompiledShader probe = fe::compileShader(fragment.source, compileOptions);
    if (!probe.ok) {
      mapDiagnosticsToStudent(fragment, probe.diagnostics);
      diagnostics.insert(diagnostics.end(), probe.diagnostics.begin(), probe.diagnostics.end());
      return nullptr;
    }
    vertexSource = {"<pipette full-screen vertex shader>", fullscreenVertexShader(probe.reflection), fe::ShaderStage::Vertex};
  } else {
    vertexSource = *vs;
  }
  ProgramResult built = buildProgram(vertexSource, fragment.source, compileOptions);
  mapDiagnosticsToStudent(fragment, built.diagnostics);
  diagnostics.insert(diagnostics.end(), built.diagnostics.begin(), built.diagnostics.end());
  if (!built.ok()) return nullptr;
  return std::make_unique<ShaderProgram>(std::move(*built.program));
}

DrawState drawStateFor(const Scene& scene, const SceneObject& o) {
  DrawState state;
  state.topology = PrimitiveTopology::Triangles;
  state.raster = o.raster;
  state.viewport = o.viewport.value_or(Viewport{0, 0, float(scene.width), float(scene.height)});
  state.depth = o.depth;
  state.targets[0].blend = o.blend;
  state.colorClearValue = scene.background;
  return state;
}

}  // namespace

bool SceneRenderer::prepareObject(const SceneObject& o, std::vector<fe::Diagnostic>& diagnostics) {
  auto p = std::make_unique<Prepared>();
  p->object = &o;
  p->program = buildObjectProgram(o, options_, p->vertexSource, p->fragment, diagnostics);
  if (!p->program) return false;
  // The mesh lives only until its attributes are bound: the draw call keeps the attribute
  // streams and the indices, so a scene of many large meshes holds each one once, not twice.
  Mesh mesh;
  try {
    mesh = makeSceneMesh(o.mesh);
  } catch (const MeshError& e) {
    diagnostics.push_back(errorAt(o.file, o.line, e.what()));
    return false;
  }
  if (o.color)
    for (MeshVertex& v : mesh.vertices) v.color = glm::vec4(*o.color, 1.0f);
  p->call.program = p->program.get();
  p->call.attributes = bindMeshAttributes(p->program->vertexShader, mesh, diagnostics);
  p->call.indices = std::move(mesh.indices);
  p->call.state = drawStateFor(scene_, o);
  p->frame = frameFor(scene_, o, p->call.state.viewport);
  p->vertexUniforms = std::make_unique<StageUniforms>(p->program->vertexShader);
  p->fragmentUniforms = std::make_unique<StageUniforms>(p->program->fragmentShader);
  p->vertexUniforms->feedBuiltins(p->frame);
  p->fragmentUniforms->feedBuiltins(p->frame);
  objects_.push_back(std::move(p));
  return true;
}

bool SceneRenderer::prepare(std::vector<fe::Diagnostic>& diagnostics) {
  bool ok = true;
  objects_.clear();
  for (const SceneObject& o : scene_.objects) ok = prepareObject(o, diagnostics) && ok;
  if (!ok) return false;
  std::vector<StageUniforms*> everyStage;
  for (auto& p : objects_) everyStage.insert(everyStage.end(), {p->vertexUniforms.get(), p->fragmentUniforms.get()});
  // Later settings win: the scene's, then each object's own, then the command line's.
  auto applyEverywhere = [&](const UniformSetting& s) {
    SettingResult r = applyUniformSetting(s, everyStage, diagnostics);
    if (r == SettingResult::NotDeclared) diagnostics.push_back(undeclaredUniformError(s, everyStage));
    ok = ok && r == SettingResult::Applied;
  };
  ok = applyBinds(everyStage, diagnostics) && ok;
  for (const UniformSetting& s : scene_.uniforms) applyEverywhere(s);
  for (auto& p : objects_) {
    StageUniforms* stages[] = {p->vertexUniforms.get(), p->fragmentUniforms.get()};
    for (const UniformSetting& s : p->object->uniforms) {
      SettingResult r = applyUniformSetting(s, stages, diagnostics);
      if (r == SettingResult::NotDeclared) diagnostics.push_back(undeclaredUniformError(s, stages));
      ok = ok && r == SettingResult::Applied;
    }
  }
  for (const UniformSetting& s : options_.overrides) applyEverywhere(s);
  ok = bindTextures(diagnostics) && ok;
  for (auto& p : objects_) {
    std::set<std::string> reported;
    std::vector<fe::Diagnostic> warnings;
    if (options_.warnUnfed) p->vertexUniforms->reportUnfed(warnings, reported);
    if (options_.warnUnfed) p->fragmentUniforms->reportUnfed(warnings, reported);
    p->vertexUniforms->reportSamplers(warnings, reported, p->boundSamplers);
    p->fragmentUniforms->reportSamplers(warnings, reported, p->boundSamplers);
    mapDiagnosticsToStudent(p->fragment, warnings);
    diagnostics.insert(diagnostics.end(), warnings.begin(), warnings.end());
    p->call.vertexUniforms = p->vertexUniforms->bindings();
    p->call.fragmentUniforms = p->fragmentUniforms->bindings();
  }
  return ok;
}

// --bind NAME=BUILTIN in every stage that declares NAME, with each object's own built-in
// values; a name no stage declares is the same error as an undeclared --set.
bool SceneRenderer::applyBinds(std::span<StageUniforms* const> everyStage, std::vector<fe::Diagnostic>& diagnostics) {
  bool ok = true;
  for (const UniformBind& b : options_.binds) {
    UniformSetting asSetting;
    asSetting.name = b.name;
    asSetting.argument = b.argument;
    bool declared = false;
    for (auto& p : objects_)
      for (StageUniforms* stage : {p->vertexUniforms.get(), p->fragmentUniforms.get()}) {
        if (!stage->has(b.name)) continue;
        declared = true;
        std::string error;
        if (!stage->bind(b, p->frame, error)) {
          diagnostics.push_back(argumentError(b.argument, error));
          ok = false;
        }
      }
    if (!declared) diagnostics.push_back(undeclaredUniformError(asSetting, everyStage)), ok = false;
  }
  return ok;
}

namespace {

// glslViewer's u_tex0Resolution (the size of u_tex0) and Shadertoy's iChannelResolution[i]
// (width, height, 1), for the samplers that got a texture; Shadertoy's unbound channels are 0.
void feedTextureSizes(StageUniforms& stage, const std::vector<ImageBinding>& images) {
  auto feed = [&](const std::string& name, std::array<int32_t, 3> size, bool shadertoy) {
    for (const fe::UniformVariable& u : stage.shader().reflection.uniforms) {
      if (u.displayName != name.substr(0, name.find('[')) || u.scalarKind != fe::ScalarKind::Float) continue;
      UniformSetting setting;
      setting.name = name;
      setting.allIntegers = false;
      for (int c = 0; c < std::min(u.componentCount, 3); ++c) setting.values.push_back(c < 2 ? size[size_t(c)] : shadertoy ? 1 : 0);
      std::string error;
      stage.apply(setting, error);  // a declaration of another shape stays as it is
    }
  };
  for (int i = 0; i < 4; ++i) feed("iChannelResolution[" + std::to_string(i) + "]", {0, 0, 0}, true);
  for (const fe::SamplerBinding& s : stage.shader().reflection.samplers)
    for (const ImageBinding& b : images) {
      if (!s.used || uint32_t(s.set) != b.set || uint32_t(s.binding) != b.binding || s.arraySize) continue;
      std::array<int32_t, 3> size = b.image->size(0);
      feed(s.displayName + "Resolution", size, false);
      if (s.displayName.starts_with("iChannel") && s.displayName.size() == 9)
        feed("iChannelResolution[" + s.displayName.substr(8) + "]", size, true);
    }
}

}  // namespace

// Textures by sampler name: the scene's, then the object's, then the command line's (the
// last spec naming a sampler wins). A non-positional spec that no object declares is an error,
// as an undeclared --set is.
bool SceneRenderer::bindTextures(std::vector<fe::Diagnostic>& diagnostics) {
  textures_ = std::make_unique<TextureBinder>();
  const size_t before = diagnostics.size();
  std::vector<const fe::CompiledShader*> everyStage;
  for (auto& p : objects_) {
    std::vector<TextureSpec> specs = scene_.textures;
    specs.insert(specs.end(), p->object->textures.begin(), p->object->textures.end());
    specs.insert(specs.end(), options_.textures.begin(), options_.textures.end());
    p->call.vertexImages = textures_->bind(p->program->vertexShader, specs, diagnostics, p->boundSamplers);
    p->call.fragmentImages = textures_->bind(p->program->fragmentShader, specs, diagnostics, p->boundSamplers);
    feedTextureSizes(*p->vertexUniforms, p->call.vertexImages);
    feedTextureSizes(*p->fragmentUniforms, p->call.fragmentImages);
    everyStage.insert(everyStage.end(), {&p->program->vertexShader, &p->program->fragmentShader});
  }
  auto declared = [&](const TextureSpec& spec) {
    uint32_t element = 0;
    for (const fe::CompiledShader* stage : everyStage)
      for (const fe::SamplerBinding& s : stage->reflection.samplers)
        if (specNamesSampler(spec.sampler, s, &element)) return true;
    return false;
  };
  auto check = [&](const std::vector<TextureSpec>& specs) {
    for (const TextureSpec& spec : specs)
      if (!spec.positional && !declared(spec)) diagnostics.push_back(undeclaredSamplerError(spec, everyStage));
  };
  check(scene_.textures);
  for (auto& p : objects_) check(p->object->textures);
  check(options_.textures);
  for (size_t i = before; i < diagnostics.size(); ++i)
    if (diagnostics[i].severity == fe::Severity::Error) return false;
  return true;
}

namespace {

// Labels sit at the top-left of their viewport, sized to it (3 font pixels per glyph pixel
// on a 400-pixel panel).
void drawObjectLabel(ColorTarget& target, const DrawState& state, const std::string& label) {
  const Viewport& vp = state.viewport;
  uint32_t scale = std::max(1u, uint32_t(std::min(vp.width, vp.height) / 130.0f));
  int32_t top = int32_t(target.height()) - int32_t(vp.y + vp.height);
  drawLabel(target, int32_t(vp.x) + int32_t(4 * scale), top + int32_t(4 * scale), label, scale, {1, 1, 1, 1});
}

}  // namespace

bool SceneRenderer::render(SceneImages& out, std::string& error) {
  unsigned threads = options_.threads ? options_.threads : std::max(1u, std::thread::hardware_concurrency());
  Renderer renderer(threads);
  if (options_.instructionBudget) renderer.setInstructionBudget(options_.instructionBudget);
  out = SceneImages{};
  ColorFormat format = options_.floatTarget ? ColorFormat::Rgba32Float : ColorFormat::Rgba8Unorm;
  out.image.emplace(FramebufferDesc{scene_.width, scene_.height, {format}, true});
  Framebuffer& fb = *out.image;
  fb.clearColor(scene_.background);
  fb.clearDepth(1.0f);
  if (options_.overdraw) {
    out.overdraw.assign(size_t(scene_.width) * scene_.height, 0);
    renderer.setOverdrawCounters(&out.overdraw);
  }
  renderer.setCapture(capture_);
  for (auto& p : objects_) {
    DrawResult r = renderer.draw(p->call, fb);
    if (!r.ok) return error = mapRuntimeError(r.error, p->fragment), false;
    out.stats.add(r.stats);
    out.drawStats.push_back(r.stats);
    ++out.draws;
  }
  renderer.setOverdrawCounters(nullptr);
  renderer.setCapture(nullptr);
  if (options_.wireframe && !drawWireframe(out, renderer, error)) return false;
  for (auto& p : objects_) {
    if (p->object->label.empty()) continue;
    drawObjectLabel(fb.colorTarget(0), p->call.state, p->object->label);
    if (out.wireframe) drawObjectLabel(out.wireframe->colorTarget(0), p->call.state, p->object->label);
  }
  return true;
}

std::vector<DrawnObject> SceneRenderer::drawnObjects(const SceneImages& images) const {
  std::vector<DrawnObject> out;
  for (size_t i = 0; i < objects_.size() && i < images.drawStats.size(); ++i) {
    const Prepared& p = *objects_[i];
    out.push_back({&p.program->vertexShader, &p.program->fragmentShader, p.call.state.raster.cullMode, images.drawStats[i]});
  }
  return out;
}

namespace {

constexpr const char* kWireFragmentShader =
    "#version 330 core\n"
    "// pipette render --dump-wireframe: every edge in one colour.\n"
    "out vec4 pipette_wireColor;\n"
    "void main() { pipette_wireColor = vec4(1.0, 0.85, 0.25, 1.0); }\n";

}  // namespace

bool SceneRenderer::drawWireframe(SceneImages& out, Renderer& renderer, std::string& error) {
  out.wireframe.emplace(*out.image);
  for (auto& p : objects_) {
    if (!p->wireProgram) {
      ProgramResult built = buildProgram(p->vertexSource, {"<pipette wireframe>", kWireFragmentShader,
                                                           fe::ShaderStage::Fragment});
      if (!built.ok()) return error = "cannot build the wireframe program:\n" + fe::formatDiagnostics(built.diagnostics), false;
      p->wireProgram = std::make_unique<ShaderProgram>(std::move(*built.program));
    }
    DrawCall lines = p->call;
    lines.program = p->wireProgram.get();
    lines.fragmentUniforms.clear();
    lines.indices = triangleEdges(p->call.indices);
    lines.state.topology = PrimitiveTopology::Lines;
    lines.state.raster.cullMode = CullMode::None;
    lines.state.targets[0].blend = BlendState{};
    // Edges on the visible surface only: test against the image's depth without writing,
    // with the lines' depth range squeezed a little toward the camera (z' = 0.999 z) so an
    // edge wins against the very triangles it borders instead of fighting them.
    lines.state.depth.func = CompareFunc::LessEqual;
    lines.state.depth.writeMask = false;
    lines.state.depthRange = {0.0f, 0.999f};
    DrawResult r = renderer.draw(lines, *out.wireframe);
    if (!r.ok) return error = r.error, false;
  }
  return true;
}

}  // namespace pipette::pipeline
