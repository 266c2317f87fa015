// Facts read from glslang's AST after a successful parse that glslang itself reports without
// a line: where each function is and whom it calls (missing `main`, recursion), where each
// global in/out/uniform is declared (link diagnostics, explicit locations), and where each
// output is first written (output_checks.hpp).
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

// The first place the code writes a stage output (an assignment, ++/--, or an out argument),
// anywhere in the shader ("static" use, as GLSL says). `name` is the variable's, or for a member
// of a built-in block (gl_PerVertex) the member's: "gl_Position", "fragColor", "pipette_FragColor".
struct OutputWrite {
  std::string name;
  int line = 0;
  int column = 0;
};

struct AstFacts {
  std::vector<FunctionFacts> functions;
  std::vector<GlobalDeclaration> globals;
  std::vector<OutputWrite> outputWrites;  // one per output written, in source order of the first write
  bool mainAlwaysDiscards = false;        // a `discard` statement at the top level of main's body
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
