// `pipette compile FILE [FILE] [--stage vert|frag] [--disasm] [--reflect] [--optimize]`:
// compiles one shader, or a vertex + fragment pair which is also link-checked; diagnostics go to
// stderr in clang style; exit 1 on any error.
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "frontend/glsl_compiler.hpp"
#include "frontend/reflection.hpp"
#include "frontend/spirv_disassembly.hpp"
#include "frontend/stage_linker.hpp"
#include "pipeline/cli/commands.hpp"

namespace pipette::cli {

namespace {

namespace fe = pipette::frontend;

constexpr const char* kUsage =
    "usage: pipette compile FILE [FILE] [--stage vert|frag] [--disasm] [--reflect] [--optimize]\n"
    "\n"
    "Compiles GLSL to SPIR-V and prints diagnostics (file:line:col). With two files, the first\n"
    "vertex and one fragment shader are also link-checked. The stage comes from the extension\n"
    "(.vert .vs .vsh / .frag .fs .fsh); use --stage for others (.glsl).\n"
    "  --disasm    print the SPIR-V disassembly\n"
    "  --reflect   print inputs, outputs, uniforms (with offsets) and samplers\n"
    "  --optimize  run spirv-opt's performance passes (as `pipette render` may)\n";

struct CompileArgs {
  std::vector<std::string> files;
  std::optional<fe::ShaderStage> stage;
  bool disasm = false, reflect = false, optimize = false, help = false;
};

bool parseArgs(const Args& args, CompileArgs& out) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--disasm") out.disasm = true;
    else if (a == "--reflect") out.reflect = true;
    else if (a == "--optimize") out.optimize = true;
    else if (a == "--help" || a == "-h") out.help = true;
    else if (a == "--stage" || a.starts_with("--stage=")) {
      std::string value = a == "--stage" ? (i + 1 < args.size() ? args[++i] : "") : a.substr(8);
      out.stage = fe::stageFromName(value);
      if (!out.stage) return std::fprintf(stderr, "pipette compile: --stage takes 'vert' or 'frag', not '%s'\n", value.c_str()), false;
    } else if (a.starts_with("--")) {
      return std::fprintf(stderr, "pipette compile: unknown option '%s'\n%s", a.c_str(), kUsage), false;
    } else {
      out.files.push_back(a);
    }
  }
  if (!out.help && (out.files.empty() || out.files.size() > 2))
    return std::fprintf(stderr, "%s", kUsage), false;
  return true;
}

std::optional<std::string> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream s;
  s << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return s.str();
}

// Stage of file `index`: its extension, else --stage, else (for a pair) vertex then fragment.
std::optional<fe::ShaderStage> stageFor(const CompileArgs& a, size_t index) {
  if (auto s = fe::stageFromPath(a.files[index])) return s;
  if (a.stage && a.files.size() == 1) return a.stage;
  if (a.files.size() == 2) return index == 0 ? fe::ShaderStage::Vertex : fe::ShaderStage::Fragment;
  return std::nullopt;
}

bool compileOne(const CompileArgs& a, size_t index, fe::CompiledShader& out) {
  const std::string& path = a.files[index];
  std::optional<fe::ShaderStage> stage = stageFor(a, index);
  if (!stage) {
    std::fprintf(stderr, "%s: error: cannot tell the shader stage from the file name; use --stage vert or --stage frag\n",
                 path.c_str());
    return false;
  }
  std::optional<std::string> text = readFile(path);
  if (!text) {
    std::fprintf(stderr, "%s: error: cannot read the file (does it exist, and may you read it?)\n", path.c_str());
    return false;
  }
  fe::CompileOptions options;
  options.optimize = a.optimize;
  out = fe::compileShader({path, *text, *stage}, options);
  std::fputs(fe::formatDiagnostics(out.diagnostics).c_str(), stderr);
  return out.ok;
}

void printLinks(const fe::LinkResult& link) {
  std::printf("varyings (fragment input <- vertex output):\n");
  for (const fe::VaryingLink& v : link.varyings) {
    std::printf("  %s (location %d) <- %s (location %d)", v.fragmentInput.c_str(), v.fragmentLocation,
                v.vertexOutput.c_str(), v.vertexLocation);
    if (!v.backVertexOutput.empty()) std::printf(", back face: %s (location %d)", v.backVertexOutput.c_str(), v.backVertexLocation);
    std::printf("\n");
  }
}

}  // namespace

int runCompile(const Args& args) {
  CompileArgs a;
  if (!parseArgs(args, a)) return 1;
  if (a.help) return std::printf("%s", kUsage), 0;
  std::vector<fe::CompiledShader> shaders(a.files.size());
  bool ok = true;
  for (size_t i = 0; i < a.files.size(); ++i) ok = compileOne(a, i, shaders[i]) && ok;
  if (!ok) return 1;
  if (shaders.size() == 2 && shaders[0].stage == shaders[1].stage) {
    std::fprintf(stderr, "pipette compile: '%s' and '%s' are both %s shaders; give one vertex and one fragment shader\n",
                 a.files[0].c_str(), a.files[1].c_str(), fe::stageName(shaders[0].stage));
    return 1;
  }
  std::optional<fe::LinkResult> link;
  if (shaders.size() == 2) {
    bool vertexFirst = shaders[0].stage == fe::ShaderStage::Vertex;
    link = fe::linkStages(shaders[vertexFirst ? 0 : 1], shaders[vertexFirst ? 1 : 0]);
    std::fputs(fe::formatDiagnostics(link->diagnostics).c_str(), stderr);
    if (!link->ok) return 1;
  }
  for (const fe::CompiledShader& s : shaders) {
    if (a.disasm) std::printf("; %s (%s shader)\n%s", s.path.c_str(), fe::stageName(s.stage), fe::disassembleSpirv(s.spirv).c_str());
    if (a.reflect) std::printf("%s: %s", s.path.c_str(), fe::formatReflection(s.reflection).c_str());
  }
  if (a.reflect && link) printLinks(*link);
  if (!a.disasm && !a.reflect) std::printf("ok\n");
  return 0;
}

}  // namespace pipette::cli
