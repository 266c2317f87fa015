// Human-readable SPIR-V (spirv-dis text with friendly names), for `pipette compile --disasm`.
#pragma once
#include <cstdint>
#include <span>
#include <string>

namespace pipette::frontend {

std::string disassembleSpirv(std::span<const uint32_t> words);

}  // namespace pipette::frontend
