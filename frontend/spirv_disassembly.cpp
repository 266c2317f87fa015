// Disassembly through SPIRV-Tools, with %names taken from OpName and no header comment noise.
#include "frontend/spirv_disassembly.hpp"

#include <spirv-tools/libspirv.hpp>

namespace pipette::frontend {

std::string disassembleSpirv(std::span<const uint32_t> words) {
  spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_3);
  std::string text;
  uint32_t options = SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT;
  if (!tools.Disassemble(words.data(), words.size(), &text, options)) return "; (the SPIR-V does not disassemble)\n";
  return text;
}

}  // namespace pipette::frontend
