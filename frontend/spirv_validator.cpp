// Runs spvtools::SpirvTools::Validate and keeps the validator's messages for the diagnostic.
#include "frontend/spirv_validator.hpp"

#include <spirv-tools/libspirv.hpp>
#include <spirv/unified1/spirv.hpp>

#include <algorithm>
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

std::optional<Diagnostic> validateIn(spv_target_env env, std::span<const uint32_t> words, const std::string& path) {
  spvtools::SpirvTools tools(env);
  std::string messages;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& pos, const char* text) {
    messages += "\n  (word " + std::to_string(pos.index) + ") " + text;
  });
  spvtools::ValidatorOptions options;
  std::vector<uint32_t> unnamed = withoutNames(words);
  if (tools.Validate(unnamed.data(), unnamed.size(), options)) return std::nullopt;
  Diagnostic d;
  d.severity = Severity::Error;
  d.file = path;
  d.message = "internal error: the SPIR-V Pipette generated does not validate (please report this "
              "with the shader):" + messages;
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

}  // namespace pipette::frontend
