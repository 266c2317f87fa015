// The debugger's expression evaluator, for `print EXPR`, DAP evaluate, watches, hovers and
// conditional breakpoints: a GLSL expression over the values the program had at a step.
//
// How: the expression is parsed (expression_parser.hpp), given GLSL's types and rules
// (vector/scalar arithmetic, matrix * vector, int to float, swizzles, constructors, built-in
// functions), written as SPIR-V with the values as constants, decoded and run on the engine
// itself, one lane. So `print normalize(v)` runs the very GLSL.std.450 routine the shader
// ran, on the same float32 words, and gets the same bits; and there is no second interpreter
// (design decisions 1 and 5). A plain name, member, swizzle or constant index is read directly.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "interpreter/debug/glsl_value.hpp"
#include "interpreter/debug/recording.hpp"

namespace pipette::interp::debug {

// What names mean where an expression is evaluated.
class NameScope {
 public:
  virtual ~NameScope() = default;
  virtual std::optional<Value> valueOf(std::string_view name) const = 0;  // nullopt: no such name here
  virtual std::vector<std::string> names() const = 0;                     // candidates for did-you-mean
  virtual const GlslType* structType(std::string_view name) const = 0;    // for constructors Light(...)
};

// The closest of `candidates` to a misspelt `name`, or "" (the front ends pass
// frontend::closestName; the evaluator's messages then say "did you mean ...?").
using NameSuggester = std::function<std::string(std::string_view name, const std::vector<std::string>& candidates)>;

struct Evaluation {
  bool ok = false;
  Value value;
  std::string error;  // e.g. "no variable 'nrml' here; did you mean 'normal'?"
};

Evaluation evaluateExpression(std::string_view text, const NameScope& scope, const NameSuggester& suggest = nullptr);

// The names at step `step` of a lane's recording: the variables in scope there (`t@19` for a
// shadowed one), with the values they had when the step began, and the module's struct types.
class RecordingScope : public NameScope {
 public:
  RecordingScope(const LaneRecording& recording, uint32_t step) : r_(recording), step_(step) {}
  std::optional<Value> valueOf(std::string_view name) const override;
  std::vector<std::string> names() const override;
  const GlslType* structType(std::string_view name) const override;

 private:
  const LaneRecording& r_;
  uint32_t step_;
};

inline Evaluation evaluateAt(std::string_view text, const LaneRecording& r, uint32_t step,
                             const NameSuggester& suggest = nullptr) {
  return evaluateExpression(text, RecordingScope(r, step), suggest);
}

}  // namespace pipette::interp::debug
