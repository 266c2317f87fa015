// pipette-interp-bench: the interpreter alone on one fragment shader (default: the
// Blinn-Phong shader of shaders/examples/phong.frag, optimized as `pipette render` runs it),
// batches of kLanes invocations with varied inputs, no rasterizer. Prints ns per invocation;
// bench/callgrind_interpreter.sh runs it under callgrind for instructions per invocation.
// Usage: pipette-interp-bench [FRAG] [--invocations N] [--unoptimized] (--help describes them)
#include <bit>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "frontend/glsl_compiler.hpp"
#include "frontend/uniform_data.hpp"
#include "interpreter/batch.hpp"

namespace {

using namespace pipette;

struct BenchArgs {
  std::string path = std::string(PIPETTE_SOURCE_DIR) + "/shaders/examples/phong.frag";
  uint64_t invocations = 16'000'000;
  bool unoptimized = false;
};

// The command line into `a`; an exit status when the program should stop here (0 after
// --help, 2 for a mistake).
std::optional<int> parseArgs(int argc, char** argv, BenchArgs& a) {
  CLI::App app("pipette-interp-bench: the interpreter alone on one fragment shader, in batches of kLanes\n"
               "invocations with varied inputs; prints ns per invocation.",
               "pipette-interp-bench");
  app.add_option("FRAG", a.path, "the fragment shader (default shaders/examples/phong.frag)")->type_name("");
  app.add_option("--invocations", a.invocations, "how many to run, in whole batches (default 16000000)")->type_name("N");
  app.add_flag("--unoptimized", a.unoptimized, "run the shader as glslang emits it, without spirv-opt");
  try {
    app.parse(argc, argv);
    if (a.invocations < interp::kLanes)
      throw CLI::ValidationError("--invocations", "takes at least one batch, " + std::to_string(interp::kLanes));
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "pipette-interp-bench: %s\n(`pipette-interp-bench --help` lists the options)\n", e.what());
    return 2;
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  BenchArgs args;
  if (std::optional<int> status = parseArgs(argc, argv, args)) return *status;
  const std::string& path = args.path;
  const uint64_t invocations = args.invocations;
  const bool optimize = !args.unoptimized;
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "%s: error: cannot read the file\n", path.c_str());
    return 1;
  }
  std::stringstream text;
  text << in.rdbuf();
  frontend::CompiledShader shader =
      frontend::compileShader({path, text.str(), frontend::ShaderStage::Fragment}, {optimize, true});
  if (!shader.ok) {
    std::fprintf(stderr, "%s", frontend::formatDiagnostics(shader.diagnostics).c_str());
    return 1;
  }
  interp::DecodeResult decoded = interp::decodeModule(shader.spirv);
  if (decoded.error) {
    std::fprintf(stderr, "%s\n", decoded.error->message.c_str());
    return 1;
  }
  interp::Batch batch(decoded.module);
  frontend::UniformData uniforms(shader.reflection);
  const float lightDir[3] = {0.5f, 0.7f, 0.6f}, lightColor[3] = {1, 1, 1}, ambient[3] = {0.1f, 0.1f, 0.12f};
  const float shininess = 48.0f;
  if (uniforms.has("uLightDir")) uniforms.set("uLightDir", lightDir);
  if (uniforms.has("uLightColor")) uniforms.set("uLightColor", lightColor);
  if (uniforms.has("uAmbient")) uniforms.set("uAmbient", ambient);
  if (uniforms.has("uShininess")) uniforms.set("uShininess", std::span<const float>(&shininess, 1));
  batch.bindBuffer(uint32_t(uniforms.set()), uint32_t(uniforms.binding()),
                   std::as_bytes(std::span<const uint8_t>(uniforms.bytes())));
  // Inputs vary by lane: positions in front of the camera (z < 0), everything else (normals,
  // colours) in the positive octant, so most lanes face the light and take the specular path.
  for (const interp::InterfaceVariable& v : decoded.module->inputs) {
    bool position = v.name.find("Position") != std::string::npos;
    for (uint32_t c = 0; c < v.words; ++c)
      for (uint32_t l = 0; l < interp::kLanes; ++l)
        batch.words(v.memoryOffset)[c * interp::kLanes + l] =
            std::bit_cast<uint32_t>((position && c == 2 ? -3.0f : 0.2f) + 0.05f * float((l * 7 + c * 3) % 11));
  }
  const uint64_t batches = invocations / interp::kLanes;
  auto start = std::chrono::steady_clock::now();
  for (uint64_t b = 0; b < batches; ++b) {
    interp::RunResult r = batch.run(interp::kAllLanes);
    if (!r.ok) {
      std::fprintf(stderr, "%s\n", r.error.c_str());
      return 1;
    }
  }
  double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %zu decoded instructions, %llu invocations, %.1f ns per invocation\n", path.c_str(),
              decoded.module->instructions.size(), (unsigned long long)(batches * interp::kLanes),
              ns / double(batches * interp::kLanes));
  return 0;
}
