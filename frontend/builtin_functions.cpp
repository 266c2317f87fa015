// glslang's TBuiltIns writes the built-in declarations of a (version, profile) as GLSL text, the
// text its own symbol tables are parsed from; the prototypes are read back out of it. Built on
// a pool allocator of its own, since glslang's strings live in one.
#include "frontend/builtin_functions.hpp"

#include <glslang/MachineIndependent/Initialize.h>

#include <algorithm>
#include <cctype>

#include "frontend/glslang_session.hpp"

namespace pipette::frontend {

namespace {

EProfile glslangProfile(const VersionDirective& v, std::string_view profile) {
  if (v.es) return EEsProfile;
  if (profile == "compatibility") return ECompatibilityProfile;
  if (profile == "core" || v.number >= 150) return ECoreProfile;  // no profile from 1.50 on is core
  return ENoProfile;
}

std::string collapseSpaces(std::string_view s) {
  std::string out;
  for (char c : s) {
    bool space = std::isspace(static_cast<unsigned char>(c));
    if (space && (out.empty() || out.back() == ' ' || out.back() == '(')) continue;
    if ((c == ',' || c == ')') && !out.empty() && out.back() == ' ') out.pop_back();
    out += space ? ' ' : c;
    if (c == ',') out += ' ';
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

bool isIdentifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Every `type name(parameters);` statement of the declarations text.
void readPrototypes(std::string_view text, std::map<std::string, std::vector<std::string>>& out) {
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find(';', start);
    if (end == std::string_view::npos) break;
    std::string_view statement = text.substr(start, end - start);
    start = end + 1;
    size_t open = statement.find('('), close = statement.rfind(')');
    if (open == std::string_view::npos || close == std::string_view::npos || close < open ||
        statement.find_first_of("{}=") != std::string_view::npos)
      continue;
    size_t nameEnd = open;
    while (nameEnd > 0 && std::isspace(static_cast<unsigned char>(statement[nameEnd - 1]))) --nameEnd;
    size_t nameStart = nameEnd;
    while (nameStart > 0 && isIdentifierChar(statement[nameStart - 1])) --nameStart;
    if (nameStart == nameEnd) continue;
    std::string name(statement.substr(nameStart, nameEnd - nameStart));
    std::string returnType = collapseSpaces(statement.substr(0, nameStart));
    if (size_t lastSpace = returnType.rfind(' '); lastSpace != std::string::npos) returnType = returnType.substr(lastSpace + 1);
    if (returnType.empty()) continue;
    std::string prototype = returnType + " " + name + "(" + collapseSpaces(statement.substr(open + 1, close - open - 1)) + ")";
    std::vector<std::string>& list = out[name];
    if (std::find(list.begin(), list.end(), prototype) == list.end()) list.push_back(prototype);
  }
}

}  // namespace

BuiltInFunctions::BuiltInFunctions(const VersionDirective& version, ShaderStage stage, std::string_view profile) {
  initializeGlslangOnce();
  glslang::TPoolAllocator* previous = &glslang::GetThreadPoolAllocator();
  glslang::TPoolAllocator pool;
  glslang::SetThreadPoolAllocator(&pool);
  {
    glslang::TBuiltIns builtIns;
    builtIns.initialize(version.number, glslangProfile(version, profile.empty() ? version.profile : profile),
                        glslang::SpvVersion());
    readPrototypes(builtIns.getCommonString().c_str(), overloads_);
    readPrototypes(builtIns.getStageString(stage == ShaderStage::Vertex ? EShLangVertex : EShLangFragment).c_str(),
                   overloads_);
  }
  glslang::SetThreadPoolAllocator(previous);
}

const std::vector<std::string>& BuiltInFunctions::overloads(std::string_view name) const {
  static const std::vector<std::string> kNone;
  auto it = overloads_.find(std::string(name));
  return it == overloads_.end() ? kNone : it->second;
}

std::vector<std::string> BuiltInFunctions::names() const {
  std::vector<std::string> out;
  for (const auto& [name, list] : overloads_) out.push_back(name);
  return out;
}

}  // namespace pipette::frontend
