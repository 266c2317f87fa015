// TestRun: the [test] commands with shader_runner's semantics. Draws go through the
// pipeline's Renderer with the fixed-function state turned into DrawState, legacy uniforms
// and attribute streams (piglit_vertex / gl_Vertex, piglit_texcoord / gl_MultiTexCoord0).
#include "pipeline/shader_test/test_run.hpp"

#include "pipeline/shader_test/probe.hpp"
#include "pipeline/shader_test/requirements.hpp"
#include "pipeline/shader_test/shader_sources.hpp"

namespace pipette::shader_test {

namespace {

using pipeline::AttributeStream;
using pipeline::PrimitiveTopology;

AttributeStream floatStream(const std::string& name, uint32_t components, std::vector<float> values) {
  AttributeStream s;
  s.name = name;
  s.components = components;
  s.floats = std::move(values);
  return s;
}

std::string firstError(const std::vector<frontend::Diagnostic>& ds) {
  for (const frontend::Diagnostic& d : ds)
    if (d.severity == frontend::Severity::Error)
      return (d.file.empty() ? "" : d.file + ":") + (d.line ? std::to_string(d.line) + ":" : "") +
             (d.column ? std::to_string(d.column) + ":" : "") + " error: " + d.message;
  return "the program did not build";
}

}  // namespace

TestRun::TestRun(const ShaderTestFile& file, const RunOptions& options, TestResult& result)
    : file_(file), options_(options), result_(result) {
  WindowSize size = windowSize(file);
  pipeline::FramebufferDesc desc;
  desc.width = uint32_t(size.width);
  desc.height = uint32_t(size.height);
  framebuffer_ = std::make_shared<pipeline::Framebuffer>(desc);
  framebuffer_->clearColor(glm::vec4(0.0f));
  framebuffer_->clearDepth(1.0f);
  renderer_.setInstructionBudget(options.instructionBudget);
  renderer_.setCapture(options.capture);
  for (const TestCommand& c : file.commands)
    if (c.kind == CommandKind::LinkError) linkErrorExpected_ = true;
}

bool TestRun::buildProgram() {
  ProgramSources sources = assembleSources(file_);
  pipeline::ProgramResult built = pipeline::buildProgram(sources.vertex.source, sources.fragment.source);
  std::vector<frontend::Diagnostic> ds = built.diagnostics;
  mapDiagnostics(sources.vertex, file_.path, ds);
  mapDiagnostics(sources.fragment, file_.path, ds);
  result_.diagnostics = frontend::formatDiagnostics(ds);
  if (built.ok()) {
    program_ = std::move(*built.program);
    uniforms_ = std::make_unique<ProgramUniforms>(*program_);
    return true;
  }
  linkError_ = firstError(ds);
  if (linkErrorExpected_) return true;  // `link error` decides
  result_.status = TestStatus::Error;
  result_.message = linkError_;
  return false;
}

void TestRun::fail(int line, const std::string& message) {
  result_.failures.push_back("line " + std::to_string(line) + ": " + message);
  if (result_.status != TestStatus::Error) result_.status = TestStatus::Fail;
}

TestRun::Outcome TestRun::requireProgram() const {
  if (program_) return std::nullopt;
  return "the program did not link: " + linkError_;
}

void TestRun::runCommands() {
  for (const TestCommand& c : file_.commands) {
    if (stopped_) break;
    if (Outcome o = runCommand(c)) fail(c.line, *o);
  }
}

TestRun::Outcome TestRun::runCommand(const TestCommand& c) {
  const std::vector<double>& n = c.numbers;
  switch (c.kind) {
    case CommandKind::DrawRect: return drawRect(c);
    case CommandKind::DrawArrays: return drawArrays(c);
    case CommandKind::Probe: return probe(c);
    case CommandKind::Uniform: {
      Outcome o = requireProgram();
      if (!o) o = uniforms_->set(c);
      stopped_ = o.has_value();  // shader_runner stops at a uniform it cannot set
      return o;
    }
    case CommandKind::ClearColor:
      clearColor_ = glm::vec4(float(n[0]), float(n[1]), float(n[2]), float(n[3]));
      clearColorBit_ = true;
      return std::nullopt;
    case CommandKind::ClearDepth:
      clearDepth_ = float(n[0]);
      clearDepthBit_ = true;
      return std::nullopt;
    case CommandKind::Clear: return clear();
    case CommandKind::Ortho:
      if (n.empty()) legacy_.ortho(0, framebuffer_->width(), 0, framebuffer_->height(), -1, 1);
      else legacy_.ortho(float(n[0]), float(n[1]), float(n[2]), float(n[3]), -1, 1);
      return std::nullopt;
    case CommandKind::Frustum:
      legacy_.frustum(float(n[0]), float(n[1]), float(n[2]), float(n[3]), float(n[4]), float(n[5]));
      return std::nullopt;
    case CommandKind::Enable: return enable(c, true);
    case CommandKind::Disable: return enable(c, false);
    case CommandKind::ClipPlane:
      if (n[0] < 0 || n[0] >= 8) return stopped_ = true, "clip plane id " + std::to_string(int(n[0])) + " out of range";
      legacy_.setClipPlane(int(n[0]), glm::dvec4(n[1], n[2], n[3], n[4]));
      return std::nullopt;
    case CommandKind::ShadeModel: legacy_.flatShade = c.mode == "flat"; return std::nullopt;
    case CommandKind::Texture: {
      Outcome o = textures_.create(c);
      stopped_ = o.has_value();
      return o;
    }
    case CommandKind::TexParameter: return textures_.setParameter(c);
    case CommandKind::Tolerance:
      for (size_t i = 0; i < n.size() && i < 4; ++i) tolerance_[i] = float(n[i]);
      return std::nullopt;
    case CommandKind::Color: legacy_.color = glm::vec4(float(n[0]), float(n[1]), float(n[2]), float(n[3])); return std::nullopt;
    case CommandKind::Hint: return std::nullopt;
    case CommandKind::LinkSuccess: return requireProgram();
    case CommandKind::DepthFunc: return depthFunc(c);
    case CommandKind::ProvokingVertex:
      if (c.mode != "first" && c.mode != "last") return "provoking vertex is first or last";
      provokingFirst_ = c.mode == "first";
      return std::nullopt;
    case CommandKind::Unsupported:
      // A feature the file needs and Pipette lacks: skip (unless it has already failed).
      if (result_.status == TestStatus::Pass) {
        result_.status = TestStatus::Skip;
        result_.message = "line " + std::to_string(c.line) + ": shader_runner's `" + c.mode +
                          "` is not implemented by Pipette's shader-test runner";
      }
      stopped_ = true;
      return std::nullopt;
    case CommandKind::LinkError:
      if (program_) return stopped_ = true, std::string("shader link error expected, but it was successful");
      return std::nullopt;
  }
  return "unhandled command";
}

TestRun::Outcome TestRun::enable(const TestCommand& c, bool on) {
  const std::string& cap = c.mode;
  for (const char* prefix : {"GL_CLIP_PLANE", "GL_CLIP_DISTANCE"})
    if (cap.starts_with(prefix) && cap.size() == std::string(prefix).size() + 1 && cap.back() >= '0' && cap.back() <= '7') {
      legacy_.enableClipPlane(cap.back() - '0', on);
      return std::nullopt;
    }
  if (cap == "GL_VERTEX_PROGRAM_TWO_SIDE") legacy_.twoSidedColor = on;
  else if (cap == "GL_DEPTH_TEST") depthTest_ = on;
  else if (cap == "GL_CULL_FACE") cull_ = on ? pipeline::CullMode::Back : pipeline::CullMode::None;
  else if (cap == "GL_PROGRAM_POINT_SIZE" || cap == "GL_VERTEX_PROGRAM_POINT_SIZE") programPointSize_ = on;
  else return stopped_ = true, "enable/disable " + cap + " is not supported by Pipette's shader-test runner";
  return std::nullopt;
}

TestRun::Outcome TestRun::depthFunc(const TestCommand& c) {
  static const std::pair<const char*, pipeline::CompareFunc> kFuncs[] = {
      {"GL_NEVER", pipeline::CompareFunc::Never},     {"GL_LESS", pipeline::CompareFunc::Less},
      {"GL_EQUAL", pipeline::CompareFunc::Equal},     {"GL_LEQUAL", pipeline::CompareFunc::LessEqual},
      {"GL_GREATER", pipeline::CompareFunc::Greater}, {"GL_NOTEQUAL", pipeline::CompareFunc::NotEqual},
      {"GL_GEQUAL", pipeline::CompareFunc::GreaterEqual}, {"GL_ALWAYS", pipeline::CompareFunc::Always}};
  for (const auto& [name, func] : kFuncs)
    if (c.mode == name) return depthFunc_ = func, std::nullopt;
  return "unknown depth function '" + c.mode + "'";
}

TestRun::Outcome TestRun::clear() {
  if (clearColorBit_) framebuffer_->clearColor(clearColor_);
  if (clearDepthBit_) framebuffer_->clearDepth(clearDepth_);
  return std::nullopt;
}

TestRun::Outcome TestRun::probe(const TestCommand& c) {
  std::optional<ProbeFailure> f = c.probe.depth ? runDepthProbe(c, tolerance_, *framebuffer_)
                                                : runProbe(c, tolerance_, framebuffer_->colorTarget(0));
  if (!f) return std::nullopt;
  if (c.probe.warn) {
    result_.failures.push_back(f->format() + " (warning only)");
    return std::nullopt;
  }
  result_.failures.push_back(f->format());
  if (result_.status != TestStatus::Error) result_.status = TestStatus::Fail;
  return std::nullopt;
}

bool TestRun::vertexInput(const std::string& name) const {
  return program_ && program_->vertexShader.reflection.findInput(name) != nullptr;
}

// The float vertex input at `location` that is neither built-in nor a lowered legacy name.
const frontend::StageVariable* TestRun::genericInputAt(int location) const {
  if (!program_) return nullptr;
  for (const frontend::StageVariable& v : program_->vertexShader.reflection.inputs)
    if (v.builtIn.empty() && !v.legacy && v.location == location && v.scalarKind == frontend::ScalarKind::Float &&
        v.columns == 1 && v.arraySize == 0)
      return &v;
  return nullptr;
}

TestRun::Outcome TestRun::drawRect(const TestCommand& c) {
  if (Outcome o = requireProgram()) return stopped_ = true, o;
  std::vector<float> n(c.numbers.begin(), c.numbers.end());
  float x = n[0], y = n[1], w = n[2], h = n[3];
  if (c.ortho) {  // window pixels to normalized device coordinates
    const double width = framebuffer_->width(), height = framebuffer_->height();
    x = float(-1.0 + 2.0 * (n[0] / width));
    y = float(-1.0 + 2.0 * (n[1] / height));
    w = float(2.0 * (n[2] / width));
    h = float(2.0 * (n[3] / height));
  }
  // piglit_draw_rect: a triangle strip (x, y) (x+w, y) (x, y+h) (x+w, y+h) at z = 0, w = 1.
  std::vector<float> verts = {x, y, 0, 1, x + w, y, 0, 1, x, y + h, 0, 1, x + w, y + h, 0, 1};
  std::vector<AttributeStream> streams;
  // piglit_draw_rect feeds generic attributes 0 (position) and 1 (texture coordinate), which
  // shader_runner binds to piglit_vertex and piglit_texcoord; a shader that names its inputs
  // otherwise (`in vec4 vertex;`, common in ES tests) still gets them at those locations
  // (and in a compatibility context attribute 0 is gl_Vertex).
  const bool named = vertexInput("piglit_vertex") || vertexInput("pipette_Vertex");
  if (vertexInput("piglit_vertex")) streams.push_back(floatStream("piglit_vertex", 4, verts));
  if (vertexInput("pipette_Vertex")) streams.push_back(floatStream("pipette_Vertex", 4, verts));
  if (const frontend::StageVariable* at0 = named ? nullptr : genericInputAt(0))
    streams.push_back(floatStream(at0->name, 4, verts));
  if (c.tex) {
    float tx = n[4], ty = n[5], tw = n[6], th = n[7];
    std::vector<float> tex = {tx, ty, tx + tw, ty, tx, ty + th, tx + tw, ty + th};
    const bool namedTex = vertexInput("piglit_texcoord") || vertexInput("pipette_MultiTexCoord0");
    if (vertexInput("piglit_texcoord")) streams.push_back(floatStream("piglit_texcoord", 2, tex));
    if (vertexInput("pipette_MultiTexCoord0")) streams.push_back(floatStream("pipette_MultiTexCoord0", 2, tex));
    if (const frontend::StageVariable* at1 = namedTex || named ? nullptr : genericInputAt(1))
      streams.push_back(floatStream(at1->name, 2, tex));
  }
  return draw(PrimitiveTopology::TriangleStrip, std::move(streams), 0, 4);
}

}  // namespace pipette::shader_test
