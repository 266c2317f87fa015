// The shader fuzz entries (fuzz_entries.hpp): GLSL through the frontend, and SPIR-V that
// SPIRV-Tools accepts through the decoder; what decodes is then run as one quad.
#include <bit>
#include <cstring>
#include <string>
#include <vector>

#include "frontend/glsl_compiler.hpp"
#include "frontend/spirv_validator.hpp"
#include "interpreter/module.hpp"
#include "interpreter/stage_runner.hpp"
#include "tests/fuzz/fuzz_entries.hpp"

namespace pipette::fuzz {

namespace {

// Runs a decoded module as one quad (four invocations, so derivatives have neighbours), with
// distinct inputs per invocation and unbound buffers and images (which read as zero). The
// budget turns a runaway loop into an error, as it does in the renderer.
void runOneQuad(const std::shared_ptr<const interp::Module>& module) {
  constexpr uint32_t kInvocations = 4;
  constexpr uint64_t kInstructionBudget = 20000;
  interp::StageRunner runner(module);
  runner.resize(kInvocations);
  runner.setInstructionBudget(kInstructionBudget);
  for (const interp::InterfaceVariable& input : module->inputs)
    for (uint32_t i = 0; i < kInvocations; ++i) {
      std::vector<uint32_t> words(input.words);
      for (uint32_t w = 0; w < input.words; ++w) words[w] = std::bit_cast<uint32_t>(0.25f * float(w + 1) + float(i));
      runner.setInputWords(input, i, words);
    }
  (void)runner.run();
}

void decodeAndRun(std::span<const uint32_t> words) {
  interp::DecodeResult decoded = interp::decodeModule(words);
  if (decoded.module) runOneQuad(decoded.module);
}

}  // namespace

void fuzzGlslFrontend(Bytes input) {
  if (input.empty()) return;
  frontend::ShaderSource source;
  source.stage = input[0] & 1 ? frontend::ShaderStage::Fragment : frontend::ShaderStage::Vertex;
  source.path = source.stage == frontend::ShaderStage::Fragment ? "fuzz.frag" : "fuzz.vert";
  source.text.assign(reinterpret_cast<const char*>(input.data()) + 1, input.size() - 1);
  frontend::CompiledShader shader = frontend::compileShader(source);
  if (shader.ok) decodeAndRun(shader.spirv);
}

void fuzzSpirvInterpreter(Bytes input) {
  std::vector<uint32_t> words(input.size() / 4);
  if (words.empty()) return;
  std::memcpy(words.data(), input.data(), words.size() * 4);
  // Only what SPIRV-Tools accepts reaches the decoder, as in every use of the interpreter.
  if (frontend::validateSpirvForOpenGl(words, "fuzz.spv")) return;
  decodeAndRun(words);
}

}  // namespace pipette::fuzz
