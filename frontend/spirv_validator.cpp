// Runs spvtools::SpirvTools::Validate and keeps the validator's messages for the diagnostic.
#include "frontend/spirv_validator.hpp"

#include <spirv-tools/libspirv.hpp>
#include <spirv/unified1/spirv.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <set>
#include <vector>

namespace pipette::frontend {

namespace {

// The validator's friendly-name table renames duplicate OpNames one suffix at a time, which is
// quadratic: thousands of glslang's "param" temporaries took half a minute. Names do not affect
// validity, so a copy without OpName/OpMemberName is validated.
std::vector<uint32_t> withoutNames(std::span<const uint32_t> words) {
  std::vector<uint32_t> out(words.begin(), words.begin() + std::min<size_t>(5, words.size()));
  for (size_t i = 5; i < words.size();) {
    uint32_t op = words[i] & 0xffff, count = words[i] >> 16;
    if (count == 0 || i + count > words.size()) return {words.begin(), words.end()};
    if (op != spv::OpName && op != spv::OpMemberName) out.insert(out.end(), words.begin() + i, words.begin() + i + count);
    i += count;
  }
  return out;
}

// The validator's messages (each "\n  (word N) text"), or nothing when `words` are valid.
std::optional<std::string> validatorMessages(spv_target_env env, std::span<const uint32_t> words) {
  spvtools::SpirvTools tools(env);
  std::string messages;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& pos, const char* text) {
    messages += "\n  (word " + std::to_string(pos.index) + ") " + text;
  });
  spvtools::ValidatorOptions options;
  std::vector<uint32_t> unnamed = withoutNames(words);
  if (tools.Validate(unnamed.data(), unnamed.size(), options)) return std::nullopt;
  return messages;
}

std::optional<Diagnostic> validateIn(spv_target_env env, std::span<const uint32_t> words, const std::string& path) {
  std::optional<std::string> messages = validatorMessages(env, words);
  if (!messages) return std::nullopt;
  Diagnostic d;
  d.severity = Severity::Error;
  d.file = path;
  d.message = "internal error: the SPIR-V Pipette generated does not validate (please report this "
              "with the shader):" + *messages;
  return d;
}

}  // namespace

bool structsHoldOpaqueTypes(std::span<const uint32_t> words) {
  std::set<uint32_t> opaque;  // opaque types and arrays of them (types come before their uses)
  for (size_t i = 5; i < words.size();) {
    uint32_t op = words[i] & 0xffff, count = words[i] >> 16;
    if (count == 0 || i + count > words.size()) return false;
    if (op == spv::OpTypeImage || op == spv::OpTypeSampler || op == spv::OpTypeSampledImage) opaque.insert(words[i + 1]);
    if ((op == spv::OpTypeArray || op == spv::OpTypeRuntimeArray) && count > 2 && opaque.count(words[i + 2]))
      opaque.insert(words[i + 1]);
    if (op == spv::OpTypeStruct)
      for (uint32_t m = 2; m < count; ++m)
        if (opaque.count(words[i + m])) return true;  // nested structs: the innermost is found first
    i += count;
  }
  return false;
}

std::optional<Diagnostic> validateSpirv(std::span<const uint32_t> words, const std::string& path) {
  return validateIn(structsHoldOpaqueTypes(words) ? SPV_ENV_OPENGL_4_5 : SPV_ENV_VULKAN_1_0, words, path);
}

std::optional<Diagnostic> validateSpirvForOpenGl(std::span<const uint32_t> words, const std::string& path) {
  return validateIn(SPV_ENV_OPENGL_4_5, words, path);
}

std::optional<std::string> spirvModuleProblem(std::span<const uint8_t> bytes, std::vector<uint32_t>& words) {
  constexpr uint32_t kMagic = 0x07230203;
  if (bytes.empty()) return "the file is empty; a SPIR-V module starts with the magic number 0x07230203";
  if (bytes.size() % 4 != 0)
    return "the file is " + std::to_string(bytes.size()) + " bytes, not a whole number of 32-bit words (cut short?)";
  words.resize(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  if (words[0] != kMagic) {
    char found[16];
    std::snprintf(found, sizeof found, "0x%08x", words[0]);
    return std::string("byte 0: the magic number is ") + found + ", not SPIR-V's 0x07230203 (not a SPIR-V module)";
  }
  if (words.size() < 5) return "the file has " + std::to_string(words.size()) + " words, fewer than SPIR-V's 5-word header (cut short?)";
  if (words.size() == 5) return "the module has a header and no instructions (cut short?)";
  if (std::optional<std::string> messages = validatorMessages(SPV_ENV_OPENGL_4_5, words))
    return "the module does not pass SPIR-V validation (OpenGL 4.5 rules):" + *messages;
  return std::nullopt;
}

}  // namespace pipette::frontend
