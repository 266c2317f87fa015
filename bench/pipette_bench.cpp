// pipette-bench: renders the reference scene (a UV sphere filling ~74% of the target, per-vertex
// position/normal/colour, depth test on, culling off) and the shader scenes (bench_scenes.hpp)
// with Pipette and with Mesa's llvmpipe in the same run, and reports milliseconds per frame,
// their ratio, and how many pixels differ. Shader scenes run Pipette on both modules, the
// unoptimized one (what debug, shader-test and the grader run) and spirv-opt's.
// llvmpipe runs in a forked child per configuration, since LP_NUM_THREADS is read once per
// process. Frame times are the median and the minimum of --frames frames after a warm-up one.
// `pipette-bench --help` lists the options (--scene, --tris, --threads, --size, --frames, --json,
// --module, --no-llvmpipe); with no selection every configuration runs.
#include <sched.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <malloc.h>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench/allocation_counter.hpp"
#include "bench/bench_scenes.hpp"
#include "bench/llvmpipe_renderer.hpp"
#include "frontend/uniform_data.hpp"
#include "pipeline/renderer.hpp"

namespace {

using namespace pipette;
using bench::Scene;

struct Config {
  std::string scene;
  uint32_t tris = 2000, threads = 1, width = 1024, height = 1024, frames = 5;
  bool optimize = true;  // Pipette runs spirv-opt's module (llvmpipe optimizes either way)
};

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

struct Measurement {
  double ms = 0;     // median frame
  double minMs = 0;  // fastest frame: what other load on the machine disturbs least
  std::vector<uint8_t> pixels;
  std::string error;
  long peakRssKb = 0;
  double allocationsPerFrame = 0;  // operator new calls per steady-state frame (all threads)
};

// The scene's textures as Pipette samples them, bound to the fragment shader's samplers.
std::vector<std::unique_ptr<pipeline::Texture>> bindTextures(const Scene& s, const frontend::CompiledShader& shader,
                                                             pipeline::DrawCall& call) {
  std::vector<std::unique_ptr<pipeline::Texture>> textures;
  pipeline::SamplerState sampler;
  sampler.minFilter = pipeline::TextureFilter::LinearMipmapLinear;
  for (const bench::BenchTexture& t : s.textures) {
    textures.push_back(std::make_unique<pipeline::Texture>(interp::ImageDim::Dim2D, false, t.levels, sampler));
    for (const frontend::SamplerBinding& b : shader.reflection.samplers)
      if (b.name == t.sampler) call.fragmentImages.push_back({uint32_t(b.set), uint32_t(b.binding), 0, textures.back().get()});
  }
  return textures;
}

Measurement measurePipette(const Config& c, const Scene& s) {
  Measurement m;
  pipeline::ProgramResult p = pipeline::buildProgram({s.vertexPath, s.vertexSource, frontend::ShaderStage::Vertex},
                                                     {s.fragmentPath, s.fragmentSource, frontend::ShaderStage::Fragment},
                                                     {c.optimize, true});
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
  const std::vector<std::unique_ptr<pipeline::Texture>> textures = bindTextures(s, p.program->fragmentShader, call);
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
    for (uint32_t unit = 0; unit < s.textures.size(); ++unit) {
      std::vector<bench::GlTextureLevel> levels;
      for (const pipeline::TextureLevel& l : s.textures[unit].levels) levels.push_back({l.width, l.height, l.texels.data()});
      gl.setTexture(unit, s.textures[unit].sampler, levels);
    }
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

// The command line: by default every sphere scene at every triangle count and thread count,
// then every shader scene on one thread at 800x600, unoptimized and optimized.
struct BenchArgs {
  std::optional<std::string> scene, module;
  std::optional<uint32_t> tris, threads;
  std::string size;
  Config base;
  bool json = false, noLlvmpipe = false;
};

void addOptions(CLI::App& app, BenchArgs& a) {
  std::vector<std::string> scenes = bench::kSphereScenes;
  scenes.insert(scenes.end(), bench::kShaderScenes.begin(), bench::kShaderScenes.end());
  app.add_option("--scene", a.scene, "one scene (default: all)")
      ->check(CLI::IsMember(scenes).description(""))
      ->type_name("flat|gouraud|phong|raymarch|fbm|lights|textured");
  app.add_option("--tris", a.tris, "sphere scenes: about this many triangles (default: 2000, 50000 and 500000)")
      ->type_name("N");
  app.add_option("--threads", a.threads, "Pipette's and llvmpipe's threads (default: 1, then 2; shader scenes 1)")
      ->check(CLI::Range(1, 256).description(""))
      ->type_name("N");
  app.add_option("--size", a.size, "the target in pixels (default 1024x1024; shader scenes 800x600)")->type_name("WxH");
  app.add_option("--module", a.module, "shader scenes: Pipette's module (default: both; sphere scenes: optimized)")
      ->check(CLI::IsMember({"unoptimized", "optimized"}).description(""))
      ->type_name("unoptimized|optimized");
  app.add_option("--frames", a.base.frames, "timed frames after the warm-up (default 5)")->type_name("N");
  app.add_flag("--json", a.json, "one JSON object a configuration, a line each");
  app.add_flag("--no-llvmpipe", a.noLlvmpipe, "Pipette alone");
}

// Every configuration the options select. Throws CLI::ValidationError for a bad --size.
std::vector<Config> configsOf(const BenchArgs& a) {
  Config base = a.base;
  bool sized = !a.size.empty();
  if (sized && std::sscanf(a.size.c_str(), "%ux%u", &base.width, &base.height) != 2)
    throw CLI::ValidationError("--size", "takes WIDTHxHEIGHT, like 1024x1024 (got '" + a.size + "')");
  std::vector<std::string> scenes = a.scene ? std::vector<std::string>{*a.scene} : bench::kSphereScenes;
  if (!a.scene) scenes.insert(scenes.end(), bench::kShaderScenes.begin(), bench::kShaderScenes.end());
  std::vector<Config> out;
  for (const std::string& sc : scenes) {
    const bool sphere = bench::isSphereScene(sc);
    std::vector<uint32_t> tris = a.tris && sphere ? std::vector<uint32_t>{*a.tris}
                                 : sphere        ? std::vector<uint32_t>{2000, 50000, 500000}
                                                 : std::vector<uint32_t>{0};
    std::vector<uint32_t> threads = a.threads ? std::vector<uint32_t>{*a.threads}
                                    : sphere  ? std::vector<uint32_t>{1, 2}
                                              : std::vector<uint32_t>{1};
    std::vector<bool> optimize = sphere      ? std::vector<bool>{true}
                                 : a.module ? std::vector<bool>{*a.module == "optimized"}
                                            : std::vector<bool>{false, true};
    for (uint32_t t : tris)
      for (uint32_t th : threads)
        for (bool o : optimize) {
          Config c = base;
          c.scene = sc, c.tris = t, c.threads = th, c.optimize = o;
          if (!sphere && !sized) c.width = 800, c.height = 600;
          out.push_back(c);
        }
  }
  return out;
}

// One configuration's figures, as a JSON line (times to 0.01 ms) or a table row.
void printResult(bool json, const Config& c, const Scene& s, const Measurement& p, const Measurement& l,
                 uint64_t mismatch) {
  const double ratio = l.ms > 0 ? p.ms / l.ms : 0, ratioMin = l.minMs > 0 ? p.minMs / l.minMs : 0;
  if (!json) {
    std::printf("%-8s %-11s %8zu %7u %12.2f %12.2f %7.2f %9.2f %10llu %12.1f\n", c.scene.c_str(),
                c.optimize ? "optimized" : "unoptimized", s.mesh.triangleCount(), c.threads, p.ms, l.ms, ratio, ratioMin,
                (unsigned long long)mismatch, p.allocationsPerFrame);
    return;
  }
  // Divided, not multiplied, by the scale: 4151 / 100.0 is the double that prints as 41.51.
  auto rounded = [](double v, double scale) { return std::round(v * scale) / scale; };
  nlohmann::ordered_json line = {{"scene", c.scene},
                                 {"module", c.optimize ? "optimized" : "unoptimized"},
                                 {"size", std::to_string(c.width) + "x" + std::to_string(c.height)},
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
  CLI::App app("pipette-bench: the reference scene and the shader scenes rendered by Pipette and by Mesa's llvmpipe\n"
               "in the same run;\n"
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
    std::printf("%-8s %-11s %8s %7s %12s %12s %7s %9s %10s %12s\n", "scene", "module", "tris", "threads", "pipette ms",
                "llvmpipe ms", "ratio", "min ratio", "mismatch", "allocs/frame");
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  sched_getaffinity(0, sizeof allowed, &allowed);
  for (const Config& c : configs) {
    pinToCpus(allowed, c.threads);
    Scene s = bench::makeScene(c.scene, c.tris, c.width, c.height);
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
