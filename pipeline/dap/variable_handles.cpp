// Variables references and the DAP Variable objects made from GLSL values (see
// variable_handles.hpp).
#include "pipeline/dap/variable_handles.hpp"

namespace pipette::dap {

namespace debug = interp::debug;

int64_t VariableHandles::add(Entry entry) {
  entries_.push_back(std::move(entry));
  return int64_t(entries_.size());
}

const VariableHandles::Entry* VariableHandles::find(int64_t reference) const {
  if (reference < 1 || uint64_t(reference) > entries_.size()) return nullptr;
  return &entries_[size_t(reference - 1)];
}

std::string childExpression(const std::string& parent, const std::string& partName) {
  if (partName.starts_with("[")) return parent + partName;
  return parent + "." + partName;
}

nlohmann::json VariableHandles::variable(const std::string& name, const debug::Value& value, const std::string& evaluateName) {
  // Long arrays are cut in the one-line text; their children list every element.
  nlohmann::json v = {{"name", name}, {"value", debug::formatValue(value, 16)}, {"type", value.type.name},
                      {"variablesReference", 0}};
  if (!evaluateName.empty()) v["evaluateName"] = evaluateName;
  std::vector<debug::ValuePart> parts = debug::partsOf(value.type);
  if (!parts.empty()) {
    v["variablesReference"] = add(ValueHandle{value, evaluateName});
    bool indexed = value.type.kind == debug::GlslType::Kind::Array || value.type.kind == debug::GlslType::Kind::Matrix;
    v[indexed ? "indexedVariables" : "namedVariables"] = parts.size();
  }
  return v;
}

nlohmann::json VariableHandles::children(const ValueHandle& parent) {
  nlohmann::json out = nlohmann::json::array();
  for (const debug::ValuePart& part : debug::partsOf(parent.value.type)) {
    debug::Value child{*part.type, {}};
    size_t end = std::min<size_t>(parent.value.words.size(), size_t(part.offset) + part.type->words);
    if (part.offset < end) child.words.assign(parent.value.words.begin() + part.offset, parent.value.words.begin() + end);
    child.words.resize(part.type->words, 0);
    std::string expression = parent.evaluateName.empty() ? "" : childExpression(parent.evaluateName, part.name);
    out.push_back(variable(part.name, child, expression));
  }
  return out;
}

}  // namespace pipette::dap
