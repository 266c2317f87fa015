// pipette-bench: renders the reference scene (a UV sphere filling ~74% of the target, per-vertex
// position/normal/colour, depth test on, culling off) with Pipette and with Mesa's llvmpipe in
// the same run, and reports milliseconds per frame, their ratio, and how many pixels differ.
// llvmpipe runs in a forked child per configuration, since LP_NUM_THREADS is read once per
// process. Frame times are the median and the minimum of --frames frames after a warm-up one.
// `pipette-bench --help` lists the options (--scene, --tris, --threads, --size, --frames, --json,
// --no-llvmpipe); with no selection every configuration runs.
#include <sched.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <malloc.h>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "bench/allocation_counter.hpp"
#include "bench/llvmpipe_renderer.hpp"
#include "frontend/uniform_data.hpp"
#include "pipeline/assets/mesh.hpp"
#include "pipeline/renderer.hpp"

namespace {

using namespace pipette;

struct Config {
  std::string scene;
  uint32_t tris = 2000, threads = 1, width = 1024, height = 1024, frames = 5;
};

struct Scene {
  pipeline::Mesh mesh;
  std::string vertexSource, fragmentSource;
  std::vector<bench::GlUniform> uniforms;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Untimed frames before the timed ones, for at least kWarmUpTime and at least one frame:
// caches, allocations and compiled code settle, and on a virtual machine so do the CPUs,
// which run a thread slower for tens of frames after idling (measured on the project's
// machine: the median of 30 two-thread frames after one warm-up frame came out 1.5-2x the
// median of 100). Both renderers get the same warm-up.
constexpr auto kWarmUpTime = std::chrono::milliseconds(300);
template <class F>
void warmUp(F&& frame) {
  const auto start = std::chrono::steady_clock::now();
  do frame();
  while (std::chrono::steady_clock::now() - start < kWarmUpTime);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Camera 2.69 units from a unit sphere with a 45 degree field of view: the sphere's outline
// has a radius of ~0.97 of the half-height, ~74% of a square target.
Scene makeScene(const Config& c) {
  Scene s;
  s.mesh = pipeline::makeUvSphereWithTriangles(c.tris);
  std::string dir = std::string(PIPETTE_SOURCE_DIR) + "/shaders/examples/";
  s.vertexSource = readFile(dir + c.scene + ".vert");
  s.fragmentSource = readFile(dir + c.scene + ".frag");
  glm::mat4 model(1.0f);
  glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 2.69f), glm::vec3(0), glm::vec3(0, 1, 0));
  glm::mat4 projection = glm::perspective(glm::radians(45.0f), float(c.width) / float(c.height), 0.1f, 10.0f);
  glm::mat4 modelView = view * model;
  glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(modelView)));
  glm::vec3 lightDir = glm::normalize(glm::vec3(0.5f, 0.7f, 0.6f));
  auto add = [&](const char* name, const float* v, size_t n) { s.uniforms.push_back({name, std::vector<float>(v, v + n)}); };
  add("uModel", glm::value_ptr(model), 16);
  add("uView", glm::value_ptr(view), 16);
  add("uProjection", glm::value_ptr(projection), 16);
  add("uModelView", glm::value_ptr(modelView), 16);
  add("uNormalMatrix", glm::value_ptr(normalMatrix), 9);
  add("uLightDir", glm::value_ptr(lightDir), 3);
  const float lightColor[3] = {1.0f, 1.0f, 1.0f}, ambient[3] = {0.1f, 0.1f, 0.12f}, shininess = 48.0f;
  const float camera[3] = {0.0f, 0.0f, 0.0f};
  add("uLightColor", lightColor, 3);
  add("uAmbient", ambient, 3);
  add("uShininess", &shininess, 1);
  add("uCameraPos", camera, 3);
  return s;
}

struct Measurement {
  double ms = 0;     // median frame
  double minMs = 0;  // fastest frame: what other load on the machine disturbs least
  std::vector<uint8_t> pixels;
  std::string error;
  long peakRssKb = 0;
  double allocationsPerFrame = 0;  // operator new calls per steady-state frame (all threads)
};

Measurement measurePipette(const Config& c, const Scene& s) {
  Measurement m;
  pipeline::ProgramResult p = pipeline::buildProgram({c.scene + ".vert", s.vertexSource, frontend::ShaderStage::Vertex},
                                                     {c.scene + ".frag", s.fragmentSource, frontend::ShaderStage::Fragment},
                                                     {true, true});
  if (!p.ok()) {
    m.error = frontend::formatDiagnostics(p.diagnostics);
    return m;
  }
  pipeline::DrawCall call;
  call.program = &*p.program;
  pipeline::AttributeStream pos, nrm, col;
  pos.location = 0, nrm.location = 1, col.location = 2;
  pos.components = nrm.components = col.components = 3;
  for (const pipeline::MeshVertex& v : s.mesh.vertices) {
    pos.floats.insert(pos.floats.end(), {v.position.x, v.position.y, v.position.z});
    nrm.floats.insert(nrm.floats.end(), {v.normal.x, v.normal.y, v.normal.z});
    col.floats.insert(col.floats.end(), {0.8f, 0.35f, 0.2f});
  }
  call.attributes = {pos, nrm, col};
  call.indices = s.mesh.indices;
  call.state.viewport = {0, 0, float(c.width), float(c.height)};
  call.state.depth.testEnable = true;
  for (int stage = 0; stage < 2; ++stage) {
    const frontend::CompiledShader& shader = stage ? p.program->fragmentShader : p.program->vertexShader;
    frontend::UniformData data(shader.reflection);
    for (const bench::GlUniform& u : s.uniforms)
      if (data.has(u.name)) data.set(u.name, std::span<const float>(u.values));
    (stage ? call.fragmentUniforms : call.vertexUniforms).push_back({uint32_t(data.set()), uint32_t(data.binding()), data.bytes()});
  }
  pipeline::Framebuffer fb({c.width, c.height, {pipeline::ColorFormat::Rgba8Unorm}, true});
  pipeline::Renderer renderer(c.threads);
  std::vector<double> times;
  times.reserve(c.frames);  // so the bench's own bookkeeping allocates nothing between frames
  auto frame = [&]() -> double {
    auto start = std::chrono::steady_clock::now();
    fb.clearColor(glm::vec4(0.1f, 0.1f, 0.12f, 1.0f));
    fb.clearDepth(1.0f);
    pipeline::DrawResult r = renderer.draw(call, fb);
    if (!r.ok) m.error = r.error;
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  warmUp([&] { frame(); });
  if (!m.error.empty()) return m;
  const uint64_t allocationsAfterWarmUp = bench::allocationCount();
  for (uint32_t f = 0; f < c.frames && m.error.empty(); ++f) times.push_back(frame());
  if (!m.error.empty()) return m;
  const uint64_t allocationsAtEnd = bench::allocationCount();
  m.ms = median(times);
  m.minMs = times.empty() ? 0.0 : *std::min_element(times.begin(), times.end());
  if (c.frames) m.allocationsPerFrame = double(allocationsAtEnd - allocationsAfterWarmUp) / c.frames;
  m.pixels = fb.colorTarget(0).readRgba8();
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  m.peakRssKb = usage.ru_maxrss;
  return m;
}

void runLlvmpipeChild(const Config& c, const Scene& s, int fd) {
  setenv("LP_NUM_THREADS", std::to_string(c.threads).c_str(), 1);
  setenv("EGL_PLATFORM", "surfaceless", 1);
  mallopt(M_MMAP_THRESHOLD, 1000000000);  // reference.md: stable llvmpipe figures need these
  mallopt(M_TRIM_THRESHOLD, 2000000000);
  bench::LlvmpipeRenderer gl(c.width, c.height);
  std::string error = gl.error();
  double ms = 0, minMs = 0;
  std::vector<uint8_t> pixels(size_t(c.width) * c.height * 4, 0);
  if (gl.ok() && gl.setProgram(s.vertexSource, s.fragmentSource)) {
    bench::GlMesh mesh;
    for (const pipeline::MeshVertex& v : s.mesh.vertices) {
      mesh.positions.insert(mesh.positions.end(), {v.position.x, v.position.y, v.position.z});
      mesh.normals.insert(mesh.normals.end(), {v.normal.x, v.normal.y, v.normal.z});
      mesh.colors.insert(mesh.colors.end(), {0.8f, 0.35f, 0.2f});
    }
    mesh.indices = s.mesh.indices;
    gl.setMesh(mesh);
    gl.setUniforms(s.uniforms);
    std::vector<double> times;
    warmUp([&] { gl.drawFrame(); });
    for (uint32_t f = 0; f < c.frames; ++f) times.push_back(gl.drawFrame());
    ms = median(times);
    minMs = times.empty() ? 0.0 : *std::min_element(times.begin(), times.end());
    pixels = gl.readRgba8();
  }
  error = gl.error();
  uint32_t length = uint32_t(error.size());
  (void)!write(fd, &ms, sizeof ms);
  (void)!write(fd, &minMs, sizeof minMs);
  (void)!write(fd, &length, sizeof length);
  (void)!write(fd, error.data(), length);
  for (size_t at = 0; at < pixels.size();) {
    ssize_t n = write(fd, pixels.data() + at, pixels.size() - at);
    if (n <= 0) break;
    at += size_t(n);
  }
  close(fd);
  _exit(0);
}

bool readAll(int fd, void* data, size_t size) {
  for (size_t at = 0; at < size;) {
    ssize_t n = read(fd, static_cast<char*>(data) + at, size - at);
    if (n <= 0) return false;
    at += size_t(n);
  }
  return true;
}

Measurement measureLlvmpipe(const Config& c, const Scene& s) {
  Measurement m;
  int fds[2];
  if (pipe(fds) != 0) { m.error = "pipe failed"; return m; }
  pid_t child = fork();
  if (child == 0) {
    close(fds[0]);
    runLlvmpipeChild(c, s, fds[1]);
  }
  close(fds[1]);
  uint32_t length = 0;
  m.pixels.resize(size_t(c.width) * c.height * 4);
  if (!readAll(fds[0], &m.ms, sizeof m.ms) || !readAll(fds[0], &m.minMs, sizeof m.minMs) ||
      !readAll(fds[0], &length, sizeof length))
    m.error = "llvmpipe child failed";
  if (m.error.empty()) {
    m.error.resize(length);
    if (!readAll(fds[0], m.error.data(), length) || !readAll(fds[0], m.pixels.data(), m.pixels.size()))
      m.error = "llvmpipe child failed";
  }
  close(fds[0]);
  waitpid(child, nullptr, 0);
  return m;
}

// Pixels where any channel differs by more than 1/255.
uint64_t mismatchedPixels(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  if (a.size() != b.size()) return a.size() / 4;
  uint64_t n = 0;
  for (size_t i = 0; i < a.size(); i += 4) {
    bool differ = false;
    for (int c = 0; c < 4; ++c) differ |= std::abs(int(a[i + c]) - int(b[i + c])) > 1;
    n += differ;
  }
  return n;
}

// Runs of `threads` threads are pinned to the same `threads` CPUs for Pipette and for the
// llvmpipe child (which inherits the mask): on a shared virtual machine the CPUs need not be
// equally fast (on the project's, one runs a frame ~1.5x slower than the other), and a ratio
// is only fair when both renderers ran on the same ones. The highest-numbered CPUs are used.
void pinToCpus(const cpu_set_t& allowed, unsigned threads) {
  cpu_set_t set;
  CPU_ZERO(&set);
  unsigned taken = 0;
  for (int cpu = CPU_SETSIZE - 1; cpu >= 0 && taken < threads; --cpu)
    if (CPU_ISSET(cpu, &allowed)) {
      CPU_SET(cpu, &set);
      ++taken;
    }
  if (taken) sched_setaffinity(0, sizeof set, &set);
}

// The command line: by default every scene, triangle count and thread count.
struct BenchArgs {
  std::optional<std::string> scene;
  std::optional<uint32_t> tris, threads;
  std::string size;
  Config base;
  bool json = false, noLlvmpipe = false;
};

void addOptions(CLI::App& app, BenchArgs& a) {
  app.add_option("--scene", a.scene, "one scene (default: all)")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}).description(""))
      ->type_name("flat|gouraud|phong");
  app.add_option("--tris", a.tris, "about this many triangles (default: 2000, 50000 and 500000)")->type_name("N");
  app.add_option("--threads", a.threads, "Pipette's and llvmpipe's threads (default: 1, then 2)")
      ->check(CLI::Range(1, 256).description(""))
      ->type_name("N");
  app.add_option("--size", a.size, "the target in pixels (default 1024x1024)")->type_name("WxH");
  app.add_option("--frames", a.base.frames, "timed frames after the warm-up (default 5)")->type_name("N");
  app.add_flag("--json", a.json, "one JSON object a configuration, a line each");
  app.add_flag("--no-llvmpipe", a.noLlvmpipe, "Pipette alone");
}

// Every configuration the options select. Throws CLI::ValidationError for a bad --size.
std::vector<Config> configsOf(const BenchArgs& a) {
  Config base = a.base;
  if (!a.size.empty() && std::sscanf(a.size.c_str(), "%ux%u", &base.width, &base.height) != 2)
    throw CLI::ValidationError("--size", "takes WIDTHxHEIGHT, like 1024x1024 (got '" + a.size + "')");
  std::vector<std::string> scenes = a.scene ? std::vector<std::string>{*a.scene} : std::vector<std::string>{"flat", "gouraud", "phong"};
  std::vector<uint32_t> tris = a.tris ? std::vector<uint32_t>{*a.tris} : std::vector<uint32_t>{2000, 50000, 500000};
  std::vector<uint32_t> threads = a.threads ? std::vector<uint32_t>{*a.threads} : std::vector<uint32_t>{1, 2};
  std::vector<Config> out;
  for (const std::string& sc : scenes)
    for (uint32_t t : tris)
      for (uint32_t th : threads) {
        Config c = base;
        c.scene = sc;
        c.tris = t;
        c.threads = th;
        out.push_back(c);
      }
  return out;
}

// One configuration's figures, as a JSON line (times to 0.01 ms) or a table row.
void printResult(bool json, const Config& c, const Scene& s, const Measurement& p, const Measurement& l,
                 uint64_t mismatch) {
  const double ratio = l.ms > 0 ? p.ms / l.ms : 0, ratioMin = l.minMs > 0 ? p.minMs / l.minMs : 0;
  if (!json) {
    std::printf("%-8s %8zu %7u %12.2f %12.2f %7.2f %9.2f %10llu %12.1f\n", c.scene.c_str(), s.mesh.triangleCount(),
                c.threads, p.ms, l.ms, ratio, ratioMin, (unsigned long long)mismatch, p.allocationsPerFrame);
    return;
  }
  // Divided, not multiplied, by the scale: 4151 / 100.0 is the double that prints as 41.51.
  auto rounded = [](double v, double scale) { return std::round(v * scale) / scale; };
  nlohmann::ordered_json line = {{"scene", c.scene},
                                 {"tris", s.mesh.triangleCount()},
                                 {"threads", c.threads},
                                 {"pipette_ms", rounded(p.ms, 100)},
                                 {"llvmpipe_ms", rounded(l.ms, 100)},
                                 {"ratio", rounded(ratio, 100)},
                                 {"mismatched_pixels", mismatch},
                                 {"pipette_peak_rss_mb", rounded(p.peakRssKb / 1024.0, 10)},
                                 {"pipette_allocations_per_frame", rounded(p.allocationsPerFrame, 10)},
                                 {"pipette_min_ms", rounded(p.minMs, 100)},
                                 {"llvmpipe_min_ms", rounded(l.minMs, 100)},
                                 {"ratio_min", rounded(ratioMin, 100)}};
  std::printf("%s\n", line.dump().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("pipette-bench: the reference scene rendered by Pipette and by Mesa's llvmpipe in the same run;\n"
               "milliseconds per frame, their ratio, and how many pixels differ.",
               "pipette-bench");
  BenchArgs args;
  addOptions(app, args);
  std::vector<Config> configs;
  try {
    app.parse(argc, argv);
    configs = configsOf(args);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "pipette-bench: %s\n(`pipette-bench --help` lists the options)\n", e.what());
    return 2;
  }
  const bool json = args.json, withLlvmpipe = !args.noLlvmpipe;
  if (!json)
    std::printf("%-8s %8s %7s %12s %12s %7s %9s %10s %12s\n", "scene", "tris", "threads", "pipette ms", "llvmpipe ms",
                "ratio", "min ratio", "mismatch", "allocs/frame");
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  sched_getaffinity(0, sizeof allowed, &allowed);
  for (const Config& c : configs) {
    pinToCpus(allowed, c.threads);
    Scene s = makeScene(c);
    Measurement p = measurePipette(c, s);
    Measurement l = withLlvmpipe ? measureLlvmpipe(c, s) : Measurement{};
    if (!p.error.empty()) { std::fprintf(stderr, "pipette: %s\n", p.error.c_str()); return 1; }
    if (!l.error.empty()) std::fprintf(stderr, "llvmpipe: %s\n", l.error.c_str());
    uint64_t mismatch = withLlvmpipe && l.error.empty() ? mismatchedPixels(p.pixels, l.pixels) : 0;
    printResult(json, c, s, p, l, mismatch);
    std::fflush(stdout);
  }
  return 0;
}
