// readUniformInitializers(): parse in glslang's OpenGL mode (no SPIR-V rules, so the
// compatibility profile and uniform initializers are as GL has them) and collect the constant
// values glslang folded onto uniform symbols.
#include "frontend/uniform_initializers.hpp"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include "frontend/glslang_session.hpp"

namespace pipette::frontend {

namespace {

class InitializerCollector : public glslang::TIntermTraverser {
 public:
  explicit InitializerCollector(std::vector<UniformInitializer>& out) : out_(out) {}

  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    if (node->getOp() != glslang::EOpLinkerObjects) return true;
    for (TIntermNode* child : node->getSequence())
      if (glslang::TIntermSymbol* s = child->getAsSymbolNode()) collect(*s);
    return false;
  }

 private:
  void collect(const glslang::TIntermSymbol& symbol) {
    const glslang::TType& type = symbol.getType();
    const glslang::TConstUnionArray& constants = symbol.getConstArray();
    if (type.getQualifier().storage != glslang::EvqUniform || constants.empty()) return;
    int at = 0;
    collectValue(type, symbol.getName().c_str(), constants, at);
  }

  // Structs (and arrays of them) become one initializer per leaf member, named as
  // UniformData names them ("s.v", "s[1].f"); glslang folds the constant in member order.
  void collectValue(const glslang::TType& type, const std::string& name, const glslang::TConstUnionArray& c, int& at) {
    if (type.isStruct()) {
      if (type.isArray()) {
        glslang::TType element(type, 0);
        for (int i = 0; i < type.getOuterArraySize(); ++i) collectValue(element, name + "[" + std::to_string(i) + "]", c, at);
        return;
      }
      for (const glslang::TTypeLoc& member : *type.getStruct())
        collectValue(*member.type, name + "." + member.type->getFieldName().c_str(), c, at);
      return;
    }
    UniformInitializer u;
    u.name = name;
    const int count = type.computeNumComponents();
    for (int i = 0; i < count && at < c.size(); ++i, ++at) {
      switch (c[at].getType()) {
        case glslang::EbtInt: u.kind = UniformInitializer::Kind::Int; u.values.push_back(c[at].getIConst()); break;
        case glslang::EbtUint: u.kind = UniformInitializer::Kind::Uint; u.values.push_back(c[at].getUConst()); break;
        case glslang::EbtBool: u.kind = UniformInitializer::Kind::Bool; u.values.push_back(c[at].getBConst() ? 1 : 0); break;
        default: u.values.push_back(c[at].getDConst()); break;
      }
    }
    out_.push_back(std::move(u));
  }

  std::vector<UniformInitializer>& out_;
};

}  // namespace

bool isDroppedInitializerWarning(const std::string& message) {
  return message.find("Ignoring initializer for uniform") != std::string::npos;
}

std::vector<UniformInitializer> readUniformInitializers(const std::string& text, ShaderStage stage) {
  initializeGlslangOnce();
  std::vector<UniformInitializer> out;
  EShLanguage language = stage == ShaderStage::Vertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(language);
  const char* strings[] = {text.c_str()};
  shader.setStrings(strings, 1);
  if (!shader.parse(GetDefaultResources(), 110, ENoProfile, false, false, EShMsgDefault)) return out;
  InitializerCollector collector(out);
  if (TIntermNode* root = shader.getIntermediate()->getTreeRoot()) root->traverse(&collector);
  return out;
}

}  // namespace pipette::frontend
