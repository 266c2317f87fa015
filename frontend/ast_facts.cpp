// A glslang AST walk that records functions, calls and global declarations, then the two checks
// on them. GLSL forbids recursion (GLSL 4.60 section 6.1.2); glslang only says "Recursion detected".
#include "frontend/ast_facts.hpp"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <map>

#include "frontend/closest_name.hpp"

namespace pipette::frontend {

namespace {

bool fromStudent(const glslang::TSourceLoc& loc) { return loc.name != nullptr && loc.line > 0; }

class FactCollector : public glslang::TIntermTraverser {
 public:
  explicit FactCollector(AstFacts& facts) : facts_(facts) {}

  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    switch (node->getOp()) {
      case glslang::EOpFunction: {
        FunctionFacts f;
        f.mangled = node->getName().c_str();
        f.name = f.mangled.substr(0, f.mangled.find('('));
        f.line = node->getLoc().line, f.column = node->getLoc().column;
        f.defined = true;
        if (f.mangled == "main(") noteTopLevelDiscard(*node);
        facts_.functions.push_back(std::move(f));
        current_ = facts_.functions.size() - 1;
        return true;
      }
      case glslang::EOpFunctionCall:
        if (current_ != kNone && node->isUserDefined())
          facts_.functions[current_].calls.push_back({node->getName().c_str(), node->getLoc().line, node->getLoc().column});
        recordOutArguments(*node);
        return true;
      case glslang::EOpLinkerObjects:
        for (TIntermNode* child : node->getSequence())
          if (glslang::TIntermSymbol* s = child->getAsSymbolNode()) recordGlobal(*s);
        return false;
      default:
        recordOutArguments(*node);  // built-ins with out parameters (modf, frexp, ...)
        return true;
    }
  }

  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* node) override {
    if (node->getOp() >= glslang::EOpAssign && node->getOp() <= glslang::EOpRightShiftAssign) recordWrite(node->getLeft());
    return true;
  }

  bool visitUnary(glslang::TVisit, glslang::TIntermUnary* node) override {
    glslang::TOperator op = node->getOp();
    if (op == glslang::EOpPostIncrement || op == glslang::EOpPostDecrement || op == glslang::EOpPreIncrement ||
        op == glslang::EOpPreDecrement)
      recordWrite(node->getOperand());
    return true;
  }

 private:
  // The function's sequence is (parameters, body); a discard among the body's own statements
  // runs for every invocation that reaches main.
  void noteTopLevelDiscard(glslang::TIntermAggregate& function) {
    glslang::TIntermSequence& parts = function.getSequence();
    glslang::TIntermAggregate* body = parts.size() > 1 ? parts[1]->getAsAggregate() : nullptr;
    if (!body) return;
    for (TIntermNode* statement : body->getSequence())
      if (glslang::TIntermBranch* b = statement->getAsBranchNode(); b && b->getFlowOp() == glslang::EOpKill)
        facts_.mainAlwaysDiscards = true;
  }

  void recordOutArguments(const glslang::TIntermAggregate& call) {
    const glslang::TQualifierList& qualifiers = call.getQualifierList();
    const glslang::TIntermSequence& args = call.getSequence();
    for (size_t i = 0; i < qualifiers.size() && i < args.size(); ++i)
      if (qualifiers[i] == glslang::EvqOut || qualifiers[i] == glslang::EvqInOut)
        if (glslang::TIntermTyped* arg = args[i]->getAsTyped()) recordWrite(arg);
  }

  // The output an l-value writes: down through indexing and swizzles to the variable, keeping
  // the member of a block written straight through the block (gl_PerVertex's gl_Position).
  void recordWrite(glslang::TIntermTyped* target) {
    const glslang::TIntermSymbol* symbol = nullptr;
    int member = -1;
    while (target && !symbol) {
      if ((symbol = target->getAsSymbolNode())) break;
      glslang::TIntermBinary* b = target->getAsBinaryNode();
      if (!b) return;
      glslang::TOperator op = b->getOp();
      if (op != glslang::EOpIndexDirect && op != glslang::EOpIndexIndirect && op != glslang::EOpIndexDirectStruct &&
          op != glslang::EOpVectorSwizzle)
        return;
      const glslang::TIntermConstantUnion* index = b->getRight()->getAsConstantUnion();
      if (op == glslang::EOpIndexDirectStruct && b->getLeft()->getAsSymbolNode() && index)
        member = index->getConstArray()[0].getIConst();
      target = b->getLeft();
    }
    if (!symbol || !symbol->getQualifier().isPipeOutput()) return;
    std::string name = symbol->getName().c_str();
    const glslang::TType& type = symbol->getType();
    if (type.getBasicType() == glslang::EbtBlock && member >= 0 && type.isStruct() &&
        member < static_cast<int>(type.getStruct()->size()))
      name = (*type.getStruct())[member].type->getFieldName().c_str();
    for (const OutputWrite& w : facts_.outputWrites)
      if (w.name == name) return;
    const glslang::TSourceLoc& loc = symbol->getLoc();
    facts_.outputWrites.push_back({name, fromStudent(loc) ? loc.line : 0, fromStudent(loc) ? loc.column : 0});
  }

  void recordGlobal(const glslang::TIntermSymbol& symbol) {
    GlobalDeclaration g;
    g.name = symbol.getName().c_str();
    const glslang::TSourceLoc& loc = symbol.getLoc();
    if (fromStudent(loc)) g.line = loc.line, g.column = loc.column;
    g.explicitLocation = symbol.getQualifier().hasLocation();
    facts_.globals.push_back(std::move(g));
    const glslang::TType& type = symbol.getType();
    if (type.getBasicType() == glslang::EbtBlock && type.getQualifier().storage == glslang::EvqUniform)
      recordBoolMembers(type, "", 0);
  }

  void recordBoolMembers(const glslang::TType& type, const std::string& prefix, int depth) {
    if (!type.isStruct() || depth > 16) return;
    for (const glslang::TTypeLoc& member : *type.getStruct()) {
      std::string path = prefix + member.type->getFieldName().c_str();
      if (member.type->getBasicType() == glslang::EbtBool) facts_.boolUniforms.push_back(path);
      recordBoolMembers(*member.type, path + ".", depth + 1);
    }
  }

  static constexpr size_t kNone = static_cast<size_t>(-1);
  AstFacts& facts_;
  size_t current_ = kNone;
};

Diagnostic at(const SourceText& source, const std::string& path, Severity severity, int line, int column,
              std::string message) {
  Diagnostic d{severity, path, line, column, std::move(message), std::string(source.line(line))};
  if (d.column <= 0 && line > 0) d.column = firstTextColumn(d.sourceLineText);
  return d;
}

std::vector<Diagnostic> missingMain(const AstFacts& facts, const SourceText& source, const std::string& path) {
  std::vector<std::string> names;
  for (const FunctionFacts& f : facts.functions) names.push_back(f.name);
  std::string nearMiss = closestName("main", names);
  for (const FunctionFacts& f : facts.functions) {
    if (f.name != nearMiss || nearMiss.empty()) continue;
    return {at(source, path, Severity::Error, f.line, findWordColumn(source.line(f.line), f.name),
               "the shader has no 'main' function; should '" + f.name + "' be 'main'?")};
  }
  int last = std::max(1, source.lineCount());
  return {at(source, path, Severity::Error, last, 0,
             "the shader has no 'main' function (every stage needs 'void main()')")};
}

// Depth-first search for a call cycle; fills `cycle` with the call sites that form it.
bool findCycle(const std::map<std::string, const FunctionFacts*>& byName, const FunctionFacts& f,
               std::map<std::string, int>& state, std::vector<std::pair<const FunctionFacts*, CallSite>>& stack,
               std::vector<std::pair<const FunctionFacts*, CallSite>>& cycle) {
  state[f.mangled] = 1;
  for (const CallSite& call : f.calls) {
    auto callee = byName.find(call.callee);
    if (callee == byName.end()) continue;
    stack.emplace_back(&f, call);
    if (state[call.callee] == 1) {
      size_t start = 0;
      while (stack[start].first->mangled != call.callee) ++start;
      cycle.assign(stack.begin() + start, stack.end());
      return true;
    }
    if (state[call.callee] == 0 && findCycle(byName, *callee->second, state, stack, cycle)) return true;
    stack.pop_back();
  }
  state[f.mangled] = 2;
  return false;
}

}  // namespace

AstFacts collectAstFacts(const glslang::TIntermediate& intermediate) {
  AstFacts facts;
  if (TIntermNode* root = intermediate.getTreeRoot()) {
    FactCollector collector(facts);
    root->traverse(&collector);
  }
  return facts;
}

std::vector<Diagnostic> checkEntryPointAndRecursion(const AstFacts& facts, const SourceText& source,
                                                    const std::string& path) {
  std::map<std::string, const FunctionFacts*> byName;
  for (const FunctionFacts& f : facts.functions) byName[f.mangled] = &f;
  if (!byName.count("main(")) return missingMain(facts, source, path);
  std::map<std::string, int> state;
  std::vector<std::pair<const FunctionFacts*, CallSite>> stack, cycle;
  for (const FunctionFacts& f : facts.functions) {
    if (state[f.mangled] != 0 || !findCycle(byName, f, state, stack, cycle)) continue;
    const auto& [caller, call] = cycle.back();
    std::string callee = call.callee.substr(0, call.callee.find('('));
    std::string chain;
    for (const auto& step : cycle) chain += step.first->name + " -> ";
    std::string message = caller->name == callee
                              ? "'" + callee + "' calls itself; GLSL does not allow recursion"
                              : "recursion: " + chain + callee + "; GLSL does not allow a function to call itself, "
                                "directly or through others";
    std::vector<Diagnostic> out{at(source, path, Severity::Error, call.line,
                                   findWordColumn(source.line(call.line), callee), message)};
    for (size_t i = 0; i + 1 < cycle.size(); ++i) {
      const auto& [from, site] = cycle[i];
      std::string to = site.callee.substr(0, site.callee.find('('));
      out.push_back(at(source, path, Severity::Note, site.line, findWordColumn(source.line(site.line), to),
                       "'" + from->name + "' calls '" + to + "' here"));
    }
    return out;
  }
  return {};
}

}  // namespace pipette::frontend
