// Runs spvtools::SpirvTools::Validate and keeps the validator's messages for the diagnostic.
#include "frontend/spirv_validator.hpp"

#include <spirv-tools/libspirv.hpp>

namespace pipette::frontend {

namespace {

std::optional<Diagnostic> validateIn(spv_target_env env, std::span<const uint32_t> words, const std::string& path) {
  spvtools::SpirvTools tools(env);
  std::string messages;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& pos, const char* text) {
    messages += "\n  (word " + std::to_string(pos.index) + ") " + text;
  });
  spvtools::ValidatorOptions options;
  if (tools.Validate(words.data(), words.size(), options)) return std::nullopt;
  Diagnostic d;
  d.severity = Severity::Error;
  d.file = path;
  d.message = "internal error: the SPIR-V Pipette generated does not validate (please report this "
              "with the shader):" + messages;
  return d;
}

}  // namespace

std::optional<Diagnostic> validateSpirv(std::span<const uint32_t> words, const std::string& path) {
  return validateIn(SPV_ENV_VULKAN_1_0, words, path);
}

std::optional<Diagnostic> validateSpirvForOpenGl(std::span<const uint32_t> words, const std::string& path) {
  return validateIn(SPV_ENV_OPENGL_4_5, words, path);
}

}  // namespace pipette::frontend
