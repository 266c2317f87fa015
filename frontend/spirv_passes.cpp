// spirv-opt driving. The inlining estimate walks OpFunction/OpFunctionCall: size(f) = own
// instructions + the sizes of the functions it calls, memoized, so 2^64 call trees cost 64 steps.
#include "frontend/spirv_passes.hpp"

#include <spirv-tools/libspirv.hpp>
#include <spirv/unified1/spirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include <algorithm>
#include <map>

#include "frontend/spirv_validator.hpp"

namespace pipette::frontend {

namespace {


struct FunctionShape {
  uint64_t ownInstructions = 0;
  std::vector<uint32_t> callees;
};

uint64_t inlinedSize(uint32_t id, std::map<uint32_t, FunctionShape>& shapes, std::map<uint32_t, uint64_t>& memo,
                     int depth) {
  if (auto it = memo.find(id); it != memo.end()) return it->second;
  auto shape = shapes.find(id);
  if (shape == shapes.end() || depth > 1000) return 0;
  memo[id] = kMaxInlinedInstructions + 1;  // a cycle counts as an explosion
  uint64_t total = shape->second.ownInstructions;
  for (uint32_t callee : shape->second.callees)
    total = std::min(total + inlinedSize(callee, shapes, memo, depth + 1), kMaxInlinedInstructions + 1);
  memo[id] = total;
  return total;
}

}  // namespace

uint64_t estimateInlinedSize(const std::vector<uint32_t>& words) {
  std::map<uint32_t, FunctionShape> shapes;
  std::vector<uint32_t> entryPoints;
  uint32_t current = 0;
  for (size_t i = 5; i < words.size();) {
    uint32_t op = words[i] & 0xffff, count = words[i] >> 16;
    if (count == 0 || i + count > words.size()) break;
    if (op == spv::OpEntryPoint && count > 2) entryPoints.push_back(words[i + 2]);
    if (op == spv::OpFunction) current = words[i + 2];
    if (current != 0) ++shapes[current].ownInstructions;
    if (op == spv::OpFunctionCall && current != 0) shapes[current].callees.push_back(words[i + 3]);
    if (op == spv::OpFunctionEnd) current = 0;
    i += count;
  }
  std::map<uint32_t, uint64_t> memo;
  uint64_t total = 0;
  for (uint32_t e : entryPoints) total = std::max(total, inlinedSize(e, shapes, memo, 0));
  return total;
}

bool optimizeSpirv(std::vector<uint32_t>& words, const std::string& path, std::vector<Diagnostic>& diagnostics) {
  uint64_t inlined = estimateInlinedSize(words);
  if (inlined > kMaxInlinedInstructions) {
    diagnostics.push_back({Severity::Note, path, 0, 0,
                           "not optimizing: inlining every function call would make more than " +
                               std::to_string(kMaxInlinedInstructions) + " instructions; the shader runs unoptimized",
                           ""});
    return false;
  }
  // Samplers inside structs are valid only under OpenGL rules (see spirv_validator.hpp).
  spvtools::Optimizer optimizer(structsHoldOpaqueTypes(words) ? SPV_ENV_OPENGL_4_5 : SPV_ENV_VULKAN_1_0);
  std::string messages;
  optimizer.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&, const char* text) {
    if (level <= SPV_MSG_ERROR) messages += std::string("\n  ") + text;
  });
  optimizer.RegisterPerformancePasses();
  std::vector<uint32_t> optimized;
  if (!optimizer.Run(words.data(), words.size(), &optimized)) {
    diagnostics.push_back({Severity::Error, path, 0, 0, "internal error: spirv-opt failed:" + messages, ""});
    return false;
  }
  if (auto invalid = validateSpirv(optimized, path)) {
    invalid->message = "after spirv-opt, " + invalid->message;
    diagnostics.push_back(*invalid);
    return false;
  }
  words = std::move(optimized);
  return true;
}

}  // namespace pipette::frontend
