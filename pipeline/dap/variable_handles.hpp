// The `variablesReference` numbers of the Debug Adapter Protocol: a scope (locals, inputs,
// uniforms, outputs of one stack frame of one lane) or a composite value (a vector, matrix,
// struct or array) whose children a variables view expands. The numbers are valid while the
// debuggee is stopped; every resume clears them, as the protocol requires.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "interpreter/debug/glsl_value.hpp"
#include "pipeline/debugger/debug_session.hpp"

namespace pipette::dap {

struct ScopeHandle {
  uint32_t lane = 0;   // quad lane (DAP thread id - 1)
  uint32_t frame = 0;  // backtrace level at the stop, innermost 0
  debugger::ScopeKind kind = debugger::ScopeKind::Locals;
};
struct ValueHandle {
  interp::debug::Value value;
  std::string evaluateName;  // the GLSL expression naming it ("light.position", "m[1]")
};

class VariableHandles {
 public:
  using Entry = std::variant<ScopeHandle, ValueHandle>;
  int64_t add(Entry entry);  // > 0
  const Entry* find(int64_t reference) const;
  void clear() { entries_.clear(); }

  // A DAP Variable for a value: its GLSL text, type, and a reference to its children when it
  // has any (vectors, matrices, structs, arrays).
  nlohmann::json variable(const std::string& name, const interp::debug::Value& value, const std::string& evaluateName);
  // The children of a composite value, as DAP Variables.
  nlohmann::json children(const ValueHandle& parent);

 private:
  std::vector<Entry> entries_;  // reference r is entries_[r - 1]
};

// How a child is named in GLSL after its parent: ".x", ".position", "[2]".
std::string childExpression(const std::string& parent, const std::string& partName);

}  // namespace pipette::dap
