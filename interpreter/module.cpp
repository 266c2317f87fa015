// Module's lookups: interface variables by name or built-in, and source-line descriptions.
#include "interpreter/module.hpp"

namespace pipette::interp {

namespace {
const InterfaceVariable* findByName(const std::vector<InterfaceVariable>& vars,
                                    std::string_view name) {
  for (const InterfaceVariable& v : vars)
    if (v.name == name) return &v;
  return nullptr;
}
}  // namespace

const InterfaceVariable* Module::findInput(std::string_view name) const {
  return findByName(inputs, name);
}

const InterfaceVariable* Module::findOutput(std::string_view name) const {
  return findByName(outputs, name);
}

const InterfaceVariable* Module::findBuiltIn(bool output, int32_t builtIn) const {
  for (const InterfaceVariable& v : output ? outputs : inputs)
    if (v.builtIn == builtIn) return &v;
  return nullptr;
}

std::string Module::describeLine(uint32_t lineIndex) const {
  if (lineIndex == 0 || lineIndex >= lines.size()) return "";
  const SourceLine& l = lines[lineIndex];
  std::string file = l.fileIndex < sourceFiles.size() ? sourceFiles[l.fileIndex] : "";
  if (file.empty()) file = "<shader>";
  std::string out = file + ":" + std::to_string(l.line);
  if (l.column) out += ":" + std::to_string(l.column);
  return out;
}

}  // namespace pipette::interp
