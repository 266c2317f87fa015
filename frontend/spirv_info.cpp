// One pass over the instruction stream. Every operand access is bounds-checked so malformed
// words make an incomplete table, never a crash.
#include "frontend/spirv_info.hpp"

namespace pipette::frontend {

std::string readLiteralString(std::span<const uint32_t> words, size_t* wordsUsed) {
  std::string s;
  size_t i = 0;
  for (; i < words.size(); ++i) {
    bool end = false;
    for (int b = 0; b < 4; ++b) {
      char c = static_cast<char>((words[i] >> (8 * b)) & 0xff);
      if (c == '\0') {
        end = true;
        break;
      }
      s += c;
    }
    if (end) break;
  }
  if (wordsUsed) *wordsUsed = i + 1;
  return s;
}

SpirvInfo::SpirvInfo(std::span<const uint32_t> words) {
  if (words.size() < 5 || words[0] != 0x07230203) return;
  for (size_t i = 5; i < words.size();) {
    uint32_t op = words[i] & 0xffff, count = words[i] >> 16;
    if (count == 0 || i + count > words.size()) return;
    readInstruction(op, words.subspan(i + 1, count - 1));
    i += count;
  }
  if (auto it = strings_.find(sourceFileId_); it != strings_.end()) sourceFile = it->second;
  valid = true;
}

void SpirvInfo::readInstruction(uint32_t op, std::span<const uint32_t> o) {
  size_t n = o.size();
  if (op >= spv::OpTypeVoid && op <= spv::OpTypePointer) return readType(op, o);
  switch (op) {
    case spv::OpString: if (n >= 1) strings_[o[0]] = readLiteralString(o.subspan(1)); break;
    case spv::OpSource: if (n >= 3) sourceFileId_ = o[2]; break;
    case spv::OpName: if (n >= 1) names[o[0]] = readLiteralString(o.subspan(1)); break;
    case spv::OpMemberName: if (n >= 2) memberNames[{o[0], o[1]}] = readLiteralString(o.subspan(2)); break;
    case spv::OpDecorate: if (n >= 2) decorations[o[0]][o[1]].assign(o.begin() + 2, o.end()); break;
    case spv::OpMemberDecorate: if (n >= 3) memberDecorations[{o[0], o[1]}][o[2]].assign(o.begin() + 3, o.end()); break;
    case spv::OpConstant: case spv::OpSpecConstant: if (n >= 3) constants[o[1]] = o[2]; break;
    case spv::OpVariable:
      if (n >= 3 && o[2] != spv::StorageClassFunction) variables.push_back({o[1], o[0], o[2]});  // not locals
      break;
    case spv::OpEntryPoint: {
      if (n < 3 || !entryPointName.empty()) break;
      executionModel = o[0];
      size_t used = 0;
      entryPointName = readLiteralString(o.subspan(2), &used);
      for (size_t k = 2 + used; k < n; ++k) interface.push_back(o[k]);
      break;
    }
    case spv::OpExecutionMode: if (n >= 2) executionModes.insert(o[1]); break;
    default: noteUse(op, o); break;
  }
}

void SpirvInfo::readType(uint32_t op, std::span<const uint32_t> o) {
  if (o.empty()) return;
  SpirvType& t = types[o[0]];
  t.op = op;
  size_t n = o.size();
  switch (op) {
    case spv::OpTypeInt: if (n >= 3) t.width = o[1], t.isSigned = o[2] != 0; break;
    case spv::OpTypeFloat: if (n >= 2) t.width = o[1]; break;
    case spv::OpTypeVector: case spv::OpTypeMatrix: if (n >= 3) t.element = o[1], t.count = o[2]; break;
    case spv::OpTypeArray: if (n >= 3) t.element = o[1], t.count = constants.count(o[2]) ? constants[o[2]] : 0; break;
    case spv::OpTypeRuntimeArray: case spv::OpTypeSampledImage: if (n >= 2) t.element = o[1]; break;
    case spv::OpTypeStruct: t.members.assign(o.begin() + 1, o.end()); break;
    case spv::OpTypePointer: if (n >= 3) t.storageClass = o[1], t.element = o[2]; break;
    case spv::OpTypeImage:
      if (n >= 7) t.element = o[1], t.dim = o[2], t.depth = o[3], t.arrayed = o[4], t.multisampled = o[5];
      break;
    default: break;
  }
}

void SpirvInfo::noteUse(uint32_t op, std::span<const uint32_t> o) {
  size_t n = o.size();
  switch (op) {
    case spv::OpLoad: if (n >= 3) usedVariables.insert(o[2]); break;
    case spv::OpStore: if (n >= 1) usedVariables.insert(o[0]); break;
    case spv::OpCopyMemory: if (n >= 2) usedVariables.insert(o[0]), usedVariables.insert(o[1]); break;
    case spv::OpFunctionCall: for (size_t k = 3; k < n; ++k) usedVariables.insert(o[k]); break;
    case spv::OpAccessChain: case spv::OpInBoundsAccessChain: case spv::OpPtrAccessChain: {
      if (n < 3) break;
      usedVariables.insert(o[2]);
      size_t first = op == spv::OpPtrAccessChain ? 4 : 3;
      if (n > first && constants.count(o[first])) usedMembers[o[2]].insert(constants[o[first]]);
      break;
    }
    default: break;
  }
}

const SpirvType* SpirvInfo::type(uint32_t id) const {
  auto it = types.find(id);
  return it == types.end() ? nullptr : &it->second;
}

const std::vector<uint32_t>* SpirvInfo::decoration(uint32_t id, uint32_t d) const {
  auto it = decorations.find(id);
  if (it == decorations.end()) return nullptr;
  auto jt = it->second.find(d);
  return jt == it->second.end() ? nullptr : &jt->second;
}

const std::vector<uint32_t>* SpirvInfo::memberDecoration(uint32_t type, uint32_t member, uint32_t d) const {
  auto it = memberDecorations.find({type, member});
  if (it == memberDecorations.end()) return nullptr;
  auto jt = it->second.find(d);
  return jt == it->second.end() ? nullptr : &jt->second;
}

std::string SpirvInfo::name(uint32_t id) const {
  auto it = names.find(id);
  return it == names.end() ? std::string() : it->second;
}

std::string SpirvInfo::memberName(uint32_t type, uint32_t member) const {
  auto it = memberNames.find({type, member});
  return it == memberNames.end() ? "member" + std::to_string(member) : it->second;
}

}  // namespace pipette::frontend
