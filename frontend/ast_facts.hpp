// Facts read from glslang's AST after a successful parse that glslang itself reports without
// a line: where each function is and whom it calls (missing `main`, recursion), and where each
// global in/out/uniform is declared (link diagnostics, explicit locations).
#pragma once
#include <string>
#include <vector>

#include "frontend/diagnostic.hpp"
#include "frontend/source_text.hpp"

namespace glslang {
class TIntermediate;
}

namespace pipette::frontend {

struct CallSite {
  std::string callee;  // mangled, e.g. "f(f1;"
  int line = 0;
  int column = 0;
};

struct FunctionFacts {
  std::string name;     // as written: "f"
  std::string mangled;  // "f(f1;"
  int line = 0;
  int column = 0;
  bool defined = false;
  std::vector<CallSite> calls;
};

struct GlobalDeclaration {
  std::string name;
  int line = 0;   // 0 when glslang kept no location, or the declaration is in the preamble
  int column = 0;
  bool explicitLocation = false;
};

struct AstFacts {
  std::vector<FunctionFacts> functions;
  std::vector<GlobalDeclaration> globals;
  // Bool members of uniform blocks ("uEnabled", "uLights.on"; no array indices), which SPIR-V
  // stores as uint: reflection uses this to report them as bool again.
  std::vector<std::string> boolUniforms;
};

AstFacts collectAstFacts(const glslang::TIntermediate& intermediate);

// "no 'main'" (pointing at a near miss such as `void Main()` when there is one) and
// "recursive call" errors at the call that closes a cycle, with notes along the cycle.
std::vector<Diagnostic> checkEntryPointAndRecursion(const AstFacts& facts, const SourceText& source,
                                                    const std::string& path);

}  // namespace pipette::frontend
