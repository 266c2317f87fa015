// Twin discovery starts at each OpFunctionCall whose argument pointer type differs from the
// callee's parameter type and walks the two pointees member by member (a union-find over type
// ids); the merge then rewrites every <id> operand, found with SPIRV-Tools' binary parser so
// that no literal is mistaken for an id.
#include "frontend/spirv_sampler_structs.hpp"

#include <spirv-tools/libspirv.h>
#include <spirv/unified1/spirv.hpp>

#include <map>
#include <set>
#include <string>
#include <tuple>

namespace pipette::frontend {

namespace {

constexpr size_t kHeaderWords = 5;

struct ParsedInstruction {
  size_t offset = 0;  // of its first word in the module
  uint32_t opcode = 0, wordCount = 0, typeId = 0, resultId = 0;
  std::vector<uint16_t> idOperands;  // word indices (from the instruction's start) of <id>s, the result excepted
};

class TwinMerger {
 public:
  explicit TwinMerger(const std::vector<uint32_t>& words) : words_(words) {}

  bool parse();
  bool findTwins();
  std::vector<uint32_t> merged();

 private:
  static spv_result_t onInstruction(void* self, const spv_parsed_instruction_t* p);
  uint32_t word(const ParsedInstruction& in, uint32_t i) const { return words_[in.offset + i]; }
  const ParsedInstruction* definition(uint32_t id) const {
    auto it = definitions_.find(id);
    return it == definitions_.end() ? nullptr : &instructions_[it->second];
  }
  uint32_t find(uint32_t id);
  bool unify(uint32_t a, uint32_t b, int depth);
  void chooseRepresentatives();
  void mergeIdenticalTypes();
  uint32_t replaced(uint32_t id) const {
    for (auto it = replacement_.find(id); it != replacement_.end(); it = replacement_.find(id)) id = it->second;
    return id;
  }
  bool moveAnnotation(const ParsedInstruction& in);
  // (target, member or ~0u, decoration kind) of an OpDecorate / OpMemberDecorate.
  std::tuple<uint32_t, uint32_t, uint32_t> decorationKey(const ParsedInstruction& in, uint32_t target) const {
    bool member = in.opcode == spv::OpMemberDecorate;
    return {target, member ? word(in, 2) : ~0u, word(in, member ? 3 : 2)};
  }

  const std::vector<uint32_t>& words_;
  std::vector<ParsedInstruction> instructions_;
  size_t nextOffset_ = kHeaderWords;
  std::map<uint32_t, size_t> definitions_;  // result id -> instruction index
  std::map<uint32_t, std::string> names_;
  std::map<uint32_t, uint32_t> parent_;       // union-find over twin type ids
  std::map<uint32_t, uint32_t> replacement_;  // removed type id -> the type that stands for it
  // Decorations present, so a moved one is not doubled.
  std::set<std::tuple<uint32_t, uint32_t, uint32_t>> decorated_;
};

spv_result_t TwinMerger::onInstruction(void* self, const spv_parsed_instruction_t* p) {
  auto& m = *static_cast<TwinMerger*>(self);
  ParsedInstruction in;
  in.offset = m.nextOffset_;
  in.opcode = p->opcode, in.wordCount = p->num_words, in.typeId = p->type_id, in.resultId = p->result_id;
  m.nextOffset_ += p->num_words;
  for (uint16_t i = 0; i < p->num_operands; ++i) {
    const spv_parsed_operand_t& op = p->operands[i];
    if (op.type == SPV_OPERAND_TYPE_ID || op.type == SPV_OPERAND_TYPE_TYPE_ID ||
        op.type == SPV_OPERAND_TYPE_MEMORY_SEMANTICS_ID || op.type == SPV_OPERAND_TYPE_SCOPE_ID)
      in.idOperands.push_back(op.offset);
  }
  if (in.resultId) m.definitions_[in.resultId] = m.instructions_.size();
  if (in.opcode == spv::OpName && in.wordCount > 2)
    m.names_[p->words[1]] = reinterpret_cast<const char*>(p->words + 2);  // NUL-terminated in the words
  m.instructions_.push_back(std::move(in));
  return SPV_SUCCESS;
}

bool TwinMerger::parse() {
  spv_context context = spvContextCreate(SPV_ENV_UNIVERSAL_1_5);
  spv_result_t result = spvBinaryParse(context, this, words_.data(), words_.size(), nullptr, onInstruction, nullptr);
  spvContextDestroy(context);
  return result == SPV_SUCCESS;
}

uint32_t TwinMerger::find(uint32_t id) {
  auto it = parent_.find(id);
  if (it == parent_.end() || it->second == id) return id;
  return it->second = find(it->second);
}

// Two declarations of one GLSL type: structs with the same name whose members are twins (or
// the same type), arrays of the same length whose elements are. Anything else is a different
// type, and the module is left alone.
bool TwinMerger::unify(uint32_t a, uint32_t b, int depth) {
  a = find(a), b = find(b);
  if (a == b) return true;
  const ParsedInstruction* ta = definition(a);
  const ParsedInstruction* tb = definition(b);
  if (!ta || !tb || ta->opcode != tb->opcode || ta->wordCount != tb->wordCount || depth > 64) return false;
  if (ta->opcode == spv::OpTypeStruct) {
    if (names_[a] != names_[b]) return false;
  } else if (ta->opcode != spv::OpTypeArray || word(*ta, 3) != word(*tb, 3)) {
    return false;
  }
  parent_[b] = a;
  for (uint32_t i = 2; i < (ta->opcode == spv::OpTypeArray ? 3u : ta->wordCount); ++i)
    if (!unify(word(*ta, i), word(*tb, i), depth + 1)) return false;
  return true;
}

bool TwinMerger::findTwins() {
  std::map<uint32_t, uint32_t> functionType;  // OpFunction id -> its OpTypeFunction
  for (const ParsedInstruction& in : instructions_)
    if (in.opcode == spv::OpFunction && in.wordCount > 4) functionType[in.resultId] = word(in, 4);
  bool mismatch = false;
  for (const ParsedInstruction& call : instructions_) {
    if (call.opcode != spv::OpFunctionCall) continue;
    const ParsedInstruction* signature = definition(functionType[word(call, 3)]);
    if (!signature || signature->opcode != spv::OpTypeFunction || signature->wordCount - 3 != call.wordCount - 4) return false;
    for (uint32_t i = 4; i < call.wordCount; ++i) {
      const ParsedInstruction* argument = definition(word(call, i));
      uint32_t argumentType = argument ? argument->typeId : 0, parameterType = word(*signature, i - 1);
      if (argumentType == parameterType) continue;
      const ParsedInstruction* pa = definition(argumentType);
      const ParsedInstruction* pp = definition(parameterType);
      if (!pa || !pp || pa->opcode != spv::OpTypePointer || pp->opcode != spv::OpTypePointer || word(*pa, 2) != word(*pp, 2))
        return false;
      if (!unify(word(*pp, 3), word(*pa, 3), 0)) return false;
      mismatch = true;
    }
  }
  if (!mismatch) return false;
  chooseRepresentatives();
  mergeIdenticalTypes();
  return true;
}

// The earliest declaration of each class stands for it: every operand of it was declared
// before it, so replacing a later twin by it never makes a forward reference.
void TwinMerger::chooseRepresentatives() {
  std::vector<uint32_t> twins;
  for (const auto& [id, parent] : parent_) twins.insert(twins.end(), {id, parent});
  std::map<uint32_t, uint32_t> earliest;  // class root -> its earliest declaration
  for (uint32_t id : twins) {
    auto [it, inserted] = earliest.emplace(find(id), id);
    if (!inserted && definitions_[id] < definitions_[it->second]) it->second = id;
  }
  for (uint32_t id : twins)
    if (uint32_t representative = earliest[find(id)]; id != representative) replacement_[id] = representative;
}

// Pointer and function types are unique in SPIR-V; once their operands are merged, a later
// identical declaration is replaced by the first.
void TwinMerger::mergeIdenticalTypes() {
  std::map<std::vector<uint32_t>, uint32_t> seen;
  for (const ParsedInstruction& in : instructions_) {
    if (in.opcode != spv::OpTypePointer && in.opcode != spv::OpTypeFunction) continue;
    std::vector<uint32_t> key = {in.opcode};
    for (uint32_t i = 2; i < in.wordCount; ++i) key.push_back(in.opcode == spv::OpTypePointer && i == 2 ? word(in, i) : replaced(word(in, i)));
    auto [it, inserted] = seen.emplace(key, in.resultId);
    if (!inserted) replacement_[in.resultId] = it->second;
  }
}

// An annotation of a removed type: its names go (the type standing for it has its own), its
// decorations move there unless that type has the same decoration already.
bool TwinMerger::moveAnnotation(const ParsedInstruction& in) {
  if (in.opcode != spv::OpDecorate && in.opcode != spv::OpMemberDecorate) return false;
  return decorated_.insert(decorationKey(in, replaced(word(in, 1)))).second;
}

std::vector<uint32_t> TwinMerger::merged() {
  for (const ParsedInstruction& in : instructions_)
    if ((in.opcode == spv::OpDecorate || in.opcode == spv::OpMemberDecorate) && !replacement_.count(word(in, 1)))
      decorated_.insert(decorationKey(in, word(in, 1)));
  std::vector<uint32_t> out(words_.begin(), words_.begin() + kHeaderWords);
  for (const ParsedInstruction& in : instructions_) {
    if (in.resultId && replacement_.count(in.resultId)) continue;  // a removed twin or duplicate
    bool annotation = in.opcode == spv::OpName || in.opcode == spv::OpMemberName || in.opcode == spv::OpDecorate ||
                      in.opcode == spv::OpMemberDecorate;
    if (annotation && replacement_.count(word(in, 1)) && !moveAnnotation(in)) continue;
    size_t start = out.size();
    out.insert(out.end(), words_.begin() + in.offset, words_.begin() + in.offset + in.wordCount);
    for (uint16_t i : in.idOperands) out[start + i] = replaced(out[start + i]);  // targets included
  }
  return out;
}

}  // namespace

bool mergeSamplerStructTwins(std::vector<uint32_t>& words) {
  if (words.size() <= kHeaderWords) return false;
  TwinMerger merger(words);
  if (!merger.parse() || !merger.findTwins()) return false;
  words = merger.merged();
  return true;
}

}  // namespace pipette::frontend
