// captureScene / captureShaderTest (debug_target.hpp): render with a DrawCapture listing the
// pixel's fragments, pick the one to debug, render again with the recorder on its batch, and
// turn what came back into a Capture.
#include "pipeline/debugger/debug_target.hpp"

#include <charconv>
#include <cstdio>
#include <sstream>

#include "pipeline/shader_test/shader_test_runner.hpp"

namespace pipette::debugger {

namespace pl = pipette::pipeline;
namespace fe = pipette::frontend;

namespace {

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The student's lines of the compiled shader: the compiled text's lines mapped back.
std::vector<std::string> studentLines(const fe::CompiledShader& shader) {
  std::vector<std::string> compiled = splitLines(shader.sourceText);
  if (shader.sourceMap.identity()) return compiled;
  std::vector<std::string> out;
  for (uint32_t line = 1;; ++line) {
    const uint32_t at = shader.sourceMap.toCompiled(line);
    if (at == 0 || at > compiled.size()) break;
    out.push_back(compiled[at - 1]);
  }
  return out;
}

// The source text and line map of the stage that was recorded.
void attachSource(Capture& c, const fe::CompiledShader& shader) {
  c.sourceMap = shader.sourceMap;
  c.legacyNames = shader.legacyNames;
  const interp::Module& m = c.module();
  c.sourceLines.assign(m.sourceFiles.size(), {});
  for (size_t f = 0; f < m.sourceFiles.size(); ++f)
    if (m.sourceFiles[f] == shader.path || m.sourceFiles.size() == 1) c.sourceLines[f] = studentLines(shader);
}

std::string pixelText(PixelCoord p) { return std::to_string(p.x) + "," + std::to_string(p.y); }

// The fragment to debug: the one asked for, else the visible one (the last written), else
// the last that reached the pixel (all were discarded or failed the depth test).
std::optional<uint32_t> chooseFragment(const std::vector<pl::PixelFragment>& fragments, const Selection& s,
                                       std::string& error) {
  if (s.fragment) {
    if (*s.fragment < fragments.size()) return *s.fragment;
    error = "--fragment " + std::to_string(*s.fragment) + ": pixel " + pixelText(s.pixel) + " has " +
            std::to_string(fragments.size()) + " fragment" + (fragments.size() == 1 ? "" : "s") + " (0 to " +
            std::to_string(fragments.size() - 1) + ")";
    return std::nullopt;
  }
  for (uint32_t i = 0; i < fragments.size(); ++i)
    if (fragments[i].final) return i;
  return uint32_t(fragments.size() - 1);
}

// What the renderer stored for the chosen fragment: the final pixel for the visible one, the
// pixel right after it for one a later fragment covered.
Written writtenFor(const pl::PixelFragment& f, const glm::vec4& finalPixel) {
  Written w;
  switch (f.fate) {
    case pl::FragmentFate::Discarded: w.kind = Written::Kind::Discarded; break;
    case pl::FragmentFate::DepthFailed: w.kind = Written::Kind::DepthFailed; break;
    case pl::FragmentFate::Written: w.color = f.final ? finalPixel : f.after; break;
  }
  return w;
}

// Renders the scene once with `capture`; the final image's colour at window (x, y) if asked.
bool renderWith(pl::SceneRenderer& renderer, pl::DrawCapture& capture, CaptureResult& out, pl::SceneImages& images) {
  renderer.setCapture(&capture);
  std::string error;
  const bool ok = renderer.render(images, error);
  renderer.setCapture(nullptr);
  capture.markFinal();
  if (!ok) out.error = error;
  return ok;
}

// Fills the fragment capture's fields common to scenes and shader tests.
std::shared_ptr<Capture> fragmentCapture(pl::DrawCapture& capture, const Selection& s, uint32_t width,
                                         uint32_t height, uint32_t chosen, const glm::vec4& finalPixel) {
  auto c = std::make_shared<Capture>();
  c->stage = Stage::Fragment;
  c->pixel = s.pixel;
  c->width = width;
  c->height = height;
  c->fragments = capture.fragments();
  c->chosenFragment = chosen;
  const pl::PixelFragment& f = c->fragments[chosen];
  c->fragCoord = glm::vec4(float(s.pixel.x) + 0.5f, float(height - 1 - s.pixel.y) + 0.5f, f.depth, f.oneOverW);
  c->draw = f.draw;
  c->written = writtenFor(f, finalPixel);
  c->recording = capture.takeRecording(chosen);
  return c;
}

bool checkPixel(const Selection& s, uint32_t width, uint32_t height, CaptureResult& out) {
  if (s.pixel.x < width && s.pixel.y < height) return true;
  out.error = "pixel " + pixelText(s.pixel) + " is outside the " + std::to_string(width) + "x" +
              std::to_string(height) + " image (x from 0 to " + std::to_string(width - 1) + ", y from 0 to " +
              std::to_string(height - 1) + ", y down from the top-left as image viewers count)";
  return false;
}

std::string noFragmentMessage(const Selection& s, const glm::vec4& background) {
  char colour[96];
  std::snprintf(colour, sizeof colour, "(%.3g, %.3g, %.3g, %.3g)", background.r, background.g, background.b,
                background.a);
  return "no fragment reached pixel " + pixelText(s.pixel) + ": it shows the background (clear) colour " + colour +
         "; pick a pixel the geometry covers";
}

// One render records every fragment at the pixel (or the one asked for); a second is needed
// only when the chosen one shared its batch with an earlier fragment of the pixel.
CaptureResult captureSceneFragment(pl::SceneRenderer& renderer, const pl::Scene& scene, const Selection& s) {
  CaptureResult out;
  if (!checkPixel(s, scene.width, scene.height, out)) return out;
  const uint32_t wy = scene.height - 1 - s.pixel.y;  // window rows count up from the bottom
  pl::SceneImages images;
  pl::DrawCapture capture = pl::DrawCapture::fragment(s.pixel.x, wy, s.fragment);
  if (!renderWith(renderer, capture, out, images)) return out;
  if (capture.fragments().empty()) return out.error = noFragmentMessage(s, scene.background), out;
  std::optional<uint32_t> chosen = chooseFragment(capture.fragments(), s, out.error);
  if (!chosen) return out;
  if (!capture.recorded(*chosen)) {
    capture = pl::DrawCapture::fragment(s.pixel.x, wy, chosen);
    if (!renderWith(renderer, capture, out, images)) return out;
  }
  if (!capture.recorded(*chosen)) return out.error = "the fragment was not recorded (a Pipette bug)", out;
  const glm::vec4 finalPixel = images.image->colorTarget(0).loadPixel(s.pixel.x, wy);
  std::shared_ptr<Capture> c = fragmentCapture(capture, s, scene.width, scene.height, *chosen, finalPixel);
  attachSource(*c, renderer.programOf(c->draw).fragmentShader);
  out.capture = std::move(c);
  return out;
}

std::shared_ptr<Capture> vertexCapture(pl::DrawCapture& capture, const Selection& s) {
  auto c = std::make_shared<Capture>();
  c->stage = Stage::Vertex;
  c->vertex = s.vertex;
  c->draw = s.draw;
  c->written.kind = Written::Kind::Vertex;
  c->written.color = capture.vertexPosition();
  c->recording = capture.takeRecording();
  return c;
}

CaptureResult captureSceneVertex(pl::SceneRenderer& renderer, const Selection& s) {
  CaptureResult out;
  if (s.draw >= renderer.objectCount())
    return out.error = "--draw " + std::to_string(s.draw) + ": the scene has " +
                       std::to_string(renderer.objectCount()) + " draw" + (renderer.objectCount() == 1 ? "" : "s"),
           out;
  pl::DrawCapture capture = pl::DrawCapture::vertex(s.vertex, s.draw);
  pl::SceneImages images;
  if (!renderWith(renderer, capture, out, images)) return out;
  if (!capture.recorded())
    return out.error = "--vertex " + std::to_string(s.vertex) + ": draw " + std::to_string(s.draw) +
                       " has no vertex with that index",
           out;
  std::shared_ptr<Capture> c = vertexCapture(capture, s);
  attachSource(*c, renderer.programOf(s.draw).vertexShader);
  out.capture = std::move(c);
  return out;
}

}  // namespace

CaptureResult captureScene(const pl::Scene& scene, const pl::SceneRenderOptions& options, const Selection& selection) {
  pl::SceneRenderOptions debugOptions = options;
  debugOptions.optimize = false;  // every line and variable of the student's source is there
  debugOptions.wireframe = false;
  debugOptions.overdraw = false;
  pl::SceneRenderer renderer(scene, debugOptions);
  CaptureResult out;
  if (!renderer.prepare(out.diagnostics)) {
    out.error = "the shaders do not compile";
    return out;
  }
  std::vector<fe::Diagnostic> diagnostics = std::move(out.diagnostics);
  out = selection.stage == Stage::Fragment ? captureSceneFragment(renderer, scene, selection)
                                           : captureSceneVertex(renderer, selection);
  out.diagnostics = std::move(diagnostics);
  return out;
}

namespace {

// One run of the .shader_test with `capture` on its draws.
shader_test::TestResult runTest(const std::string& path, pl::DrawCapture& capture) {
  shader_test::RunOptions options;
  options.keepFramebuffer = true;
  options.keepProgram = true;
  options.capture = &capture;
  shader_test::TestResult r = shader_test::runShaderTestFile(path, options);
  capture.markFinal();
  return r;
}

bool testRan(const shader_test::TestResult& r, CaptureResult& out) {
  if (r.program && r.framebuffer) return true;
  out.error = r.path + ": " + (r.message.empty() ? "the test did not run" : r.message);
  if (!r.diagnostics.empty()) out.error += "\n" + r.diagnostics;
  return false;
}

}  // namespace

CaptureResult captureShaderTest(const std::string& path, const Selection& s) {
  CaptureResult out;
  if (s.stage == Stage::Vertex) {
    pl::DrawCapture capture = pl::DrawCapture::vertex(s.vertex, s.draw);
    shader_test::TestResult r = runTest(path, capture);
    if (!testRan(r, out)) return out;
    if (!capture.recorded())
      return out.error = path + ": draw " + std::to_string(s.draw) + " has no vertex " + std::to_string(s.vertex) +
                         " (the test made " + std::to_string(capture.drawsSeen()) + " draws)",
             out;
    std::shared_ptr<Capture> c = vertexCapture(capture, s);
    attachSource(*c, r.program->vertexShader);
    out.capture = std::move(c);
    return out;
  }
  shader_test::TestResult first = shader_test::runShaderTestFile(path, {true, 250'000, true, nullptr});
  if (!testRan(first, out)) return out;
  const uint32_t width = first.framebuffer->width(), height = first.framebuffer->height();
  if (!checkPixel(s, width, height, out)) return out;
  const uint32_t wy = height - 1 - s.pixel.y;
  pl::DrawCapture capture = pl::DrawCapture::fragment(s.pixel.x, wy, s.fragment);
  shader_test::TestResult r = runTest(path, capture);
  if (!testRan(r, out)) return out;
  if (capture.fragments().empty())
    return out.error = noFragmentMessage(s, r.framebuffer->colorTarget(0).loadPixel(s.pixel.x, wy)), out;
  std::optional<uint32_t> chosen = chooseFragment(capture.fragments(), s, out.error);
  if (!chosen) return out;
  if (!capture.recorded(*chosen)) {
    capture = pl::DrawCapture::fragment(s.pixel.x, wy, chosen);
    r = runTest(path, capture);
    if (!testRan(r, out)) return out;
  }
  if (!capture.recorded(*chosen)) return out.error = "the fragment was not recorded (a Pipette bug)", out;
  const glm::vec4 finalPixel = r.framebuffer->colorTarget(0).loadPixel(s.pixel.x, wy);
  std::shared_ptr<Capture> c = fragmentCapture(capture, s, width, height, *chosen, finalPixel);
  attachSource(*c, r.program->fragmentShader);
  out.capture = std::move(c);
  return out;
}

std::optional<PixelCoord> parsePixel(const std::string& text) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos) return std::nullopt;
  PixelCoord p;
  auto whole = [](std::string_view t, uint32_t& v) {
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && ptr == t.data() + t.size() && !t.empty();
  };
  std::string_view all(text);
  if (!whole(all.substr(0, comma), p.x) || !whole(all.substr(comma + 1), p.y)) return std::nullopt;
  return p;
}

}  // namespace pipette::debugger
