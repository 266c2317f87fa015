// `pipette compile FILE [FILE] [--stage vert|frag] [--disasm] [--reflect] [--optimize]`:
// compiles one shader (a fragment-only Shadertoy or Book-of-Shaders file as `pipette render`
// wraps it), or a vertex + fragment pair which is also link-checked, and loads each into the
// interpreter (which refuses what Pipette cannot run); `--spirv FILE.spv` checks a SPIR-V binary
// the same way. Diagnostics go to stderr in clang style; exit 1 on any error in the shaders, 2 on
// a bad command line.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "frontend/glsl_compiler.hpp"
#include "frontend/reflection.hpp"
#include "frontend/spirv_disassembly.hpp"
#include "frontend/stage_from_text.hpp"
#include "frontend/spirv_validator.hpp"
#include "interpreter/module.hpp"
#include "pipeline/program.hpp"
#include "frontend/stage_linker.hpp"
#include "pipeline/scene/fullscreen_shader.hpp"
#include "pipeline/cli/commands.hpp"

namespace pipette::cli {

namespace {

namespace fe = pipette::frontend;
namespace pl = pipette::pipeline;

constexpr const char* kDescription =
    "compile GLSL to SPIR-V; print diagnostics, disassembly, reflection\n"
    "Compiles GLSL to SPIR-V and prints diagnostics (file:line:col). With two files, the first\n"
    "vertex and one fragment shader are also link-checked. The stage comes from the extension\n"
    "(.vert .vs .vsh / .frag .fs .fsh), else from what the code uses (gl_Position, gl_FragColor,\n"
    "mainImage...); --stage is needed only when neither tells. A fragment shader alone compiles as\n"
    "pipette render draws it: a Shadertoy mainImage gets the same wrapper (iTime, iResolution...).\n";

struct CompileArgs {
  std::vector<std::string> files;
  std::string stageName;
  std::optional<fe::ShaderStage> stage;
  bool disasm = false, reflect = false, optimize = false, spirv = false;
  std::vector<std::string> texts;  // the files' contents, read before the stages are told
};

// Stage of file `index`: its extension, else --stage, else what its code uses (gl_FragColor,
// mainImage, gl_Position...), else (for a pair) vertex then fragment, as pipette render takes them.
std::optional<fe::ShaderStage> stageFor(const CompileArgs& a, size_t index) {
  if (auto s = fe::stageFromPath(a.files[index])) return s;
  if (a.stage && a.files.size() == 1) return a.stage;
  if (auto s = fe::stageFromText(a.texts[index])) return s;
  if (a.files.size() == 2) return index == 0 ? fe::ShaderStage::Vertex : fe::ShaderStage::Fragment;
  return std::nullopt;
}

std::optional<std::string> readFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::nullopt;  // opens, and reads as empty
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream s;
  s << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return s.str();
}

// The files and the stage option, checked before anything is compiled: one or two readable
// files whose stages are known, and one of each stage for a pair. False (the message printed)
// when a file cannot be read.
bool checkArgs(CompileArgs& a) {
  if (a.files.empty() || a.files.size() > 2)
    throw UsageError("give one shader, or a vertex and a fragment shader to link (got " + std::to_string(a.files.size()) +
                     " files)");
  if (!a.stageName.empty()) {
    a.stage = fe::stageFromName(a.stageName);
    if (!a.stage) throw UsageError("--stage takes 'vert' or 'frag', not '" + a.stageName + "'");
  }
  if (a.spirv) {
    if (a.files.size() != 1) throw UsageError("--spirv takes one SPIR-V file (got " + std::to_string(a.files.size()) + ")");
    return true;  // checkSpirvFile reads it as words
  }
  for (const std::string& file : a.files)
    if (const char* stage = unsupportedStageOf(file)) throw UsageError(unsupportedStageMessage(file, stage));
  bool readable = true;
  for (const std::string& path : a.files) {
    std::optional<std::string> text = readFile(path);
    if (!text) std::fprintf(stderr, "%s: error: cannot read the file (does it exist, and may you read it?)\n", path.c_str());
    readable = readable && text;
    a.texts.push_back(text.value_or(""));
  }
  if (!readable) return false;
  for (size_t i = 0; i < a.files.size(); ++i)
    if (!stageFor(a, i))
      throw UsageError(a.files[i] + ": cannot tell the shader stage: the file name does not say (.vert .vs / .frag .fs), "
                       "and the code uses nothing only one stage has (gl_Position, gl_FragColor, ...); use --stage vert "
                       "or --stage frag");
  if (a.files.size() == 2 && *stageFor(a, 0) == *stageFor(a, 1))
    throw UsageError("'" + a.files[0] + "' and '" + a.files[1] + "' are both " + fe::stageName(*stageFor(a, 0)) +
                     " shaders; give one vertex and one fragment shader");
  return true;
}

// One file compiled as pipette render would: a fragment shader given alone is what render draws
// on a full-screen quad, so a Shadertoy one gets the same wrapper, and its messages the
// student's line numbers.
bool compileOne(const CompileArgs& a, size_t index, fe::CompiledShader& out) {
  fe::CompileOptions options;
  options.optimize = a.optimize;
  fe::ShaderSource source{a.files[index], a.texts[index], *stageFor(a, index)};
  bool alone = a.files.size() == 1 && source.stage == fe::ShaderStage::Fragment;
  pl::WrappedFragmentShader wrapped = alone ? pl::wrapFragmentShader(source)
                                                 : pl::WrappedFragmentShader{source, false, 0, 0, source.text};
  out = fe::compileShader(wrapped.source, options);
  pl::mapDiagnosticsToStudent(wrapped, out.diagnostics);
  // What compiles but Pipette cannot run (doubles, atomics, image stores) is refused here as
  // `pipette render` would refuse it, at the line that uses it.
  std::shared_ptr<const pipette::interp::Module> module;
  if (out.ok && !pipette::pipeline::decodeShader(out, module, out.diagnostics)) out.ok = false;
  std::fputs(fe::formatDiagnostics(out.diagnostics).c_str(), stderr);
  return out.ok;
}

// A SPIR-V binary given as a file: whole words, the magic number, the validator, then the
// interpreter's decoder, which refuses what Pipette cannot run. Exit 0 ("ok") or 1.
int checkSpirvFile(const CompileArgs& a) {
  const std::string& path = a.files[0];
  std::optional<std::string> bytes = readFile(path);
  if (!bytes) {
    std::fprintf(stderr, "%s: error: cannot read the file (does it exist, and may you read it?)\n", path.c_str());
    return 1;
  }
  std::vector<uint32_t> words;
  const auto* data = reinterpret_cast<const uint8_t*>(bytes->data());
  if (std::optional<std::string> problem = fe::spirvModuleProblem({data, bytes->size()}, words)) {
    std::fprintf(stderr, "%s: error: %s\n", path.c_str(), problem->c_str());
    return 1;
  }
  pipette::interp::DecodeResult decoded = pipette::interp::decodeModule(words);
  if (decoded.error) {
    std::fprintf(stderr, "%s: error: Pipette cannot run this module: %s\n", path.c_str(), decoded.error->message.c_str());
    return 1;
  }
  if (a.disasm) std::printf("; %s\n%s", path.c_str(), fe::disassembleSpirv(words).c_str());
  else std::printf("ok\n");
  return 0;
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

int runCompile(CompileArgs& a) {
  if (!checkArgs(a)) return 1;
  if (a.spirv) return checkSpirvFile(a);
  std::vector<fe::CompiledShader> shaders(a.files.size());
  bool ok = true;
  for (size_t i = 0; i < a.files.size(); ++i) ok = compileOne(a, i, shaders[i]) && ok;
  if (!ok) return 1;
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

}  // namespace

Command addCompileCommand(CLI::App& app) {
  auto a = std::make_shared<CompileArgs>();
  CLI::App* c = app.add_subcommand("compile", kDescription);
  c->footer("Exit status: 0 when the shaders compile (and link), 1 on an error in them or a file that\n"
            "cannot be read, 2 on a bad command line.");
  c->add_option("FILE", a->files, "a vertex or fragment shader; two files are a pair")->type_name("");
  c->add_option("--stage", a->stageName, "the stage of a file whose extension does not tell it")->type_name("vert|frag");
  c->add_flag("--disasm", a->disasm, "print the SPIR-V disassembly");
  c->add_flag("--reflect", a->reflect, "print inputs, outputs, uniforms (with offsets) and samplers");
  c->add_flag("--spirv", a->spirv, "FILE is a SPIR-V binary (.spv): validate it and load it as Pipette would");
  c->add_flag("--optimize", a->optimize, "run spirv-opt's performance passes (as `pipette render` may)");
  return {c, [a] { return runCompile(*a); }};
}

}  // namespace pipette::cli
