// Writes the seed corpus of the spirv_interpreter fuzz target: every shader given (.vert and
// .frag files, and the shader sections of .shader_test files) compiled by Pipette's own
// frontend, as the SPIR-V words the interpreter is handed in real use, one .spv file each.
// Usage: pipette_spirv_seeds OUTPUT_DIR FILE...
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "frontend/glsl_compiler.hpp"
#include "pipeline/shader_test/shader_test_file.hpp"

namespace {

namespace fe = pipette::frontend;
namespace fs = std::filesystem;

// Compiles one shader and, when it compiles, writes its words to `out`; true if written.
bool writeSeed(const fe::ShaderSource& source, const fs::path& out) {
  fe::CompiledShader shader = fe::compileShader(source);
  if (!shader.ok) return false;
  std::ofstream file(out, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(shader.spirv.data()), std::streamsize(shader.spirv.size() * 4));
  return bool(file);
}

std::vector<fe::ShaderSource> shadersOf(const std::string& path, const std::string& text) {
  if (auto stage = fe::stageFromPath(path)) return {{path, text, *stage}};
  std::vector<fe::ShaderSource> sources;
  if (!path.ends_with(".shader_test")) return sources;
  pipette::shader_test::ParseResult parsed = pipette::shader_test::parseShaderTest(path, text);
  if (!parsed.file) return sources;
  for (const auto& s : parsed.file->shaders) {
    if (s.stage == pipette::shader_test::ShaderSection::Stage::Other || s.passthrough) continue;
    bool vertex = s.stage == pipette::shader_test::ShaderSection::Stage::Vertex;
    sources.push_back({path, s.source, vertex ? fe::ShaderStage::Vertex : fe::ShaderStage::Fragment});
  }
  return sources;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_DIR FILE...\n", argv[0]);
    return 2;
  }
  fs::path outDir = argv[1];
  fs::create_directories(outDir);
  int written = 0;
  for (int i = 2; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    int index = 0;
    for (const fe::ShaderSource& source : shadersOf(argv[i], text.str())) {
      std::string name = std::to_string(i) + "-" + fs::path(argv[i]).filename().string() + "." + std::to_string(index++) + ".spv";
      written += writeSeed(source, outDir / name);
    }
  }
  std::printf("%d SPIR-V seeds in %s\n", written, outDir.c_str());
  return written > 0 ? 0 : 1;
}
