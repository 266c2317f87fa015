// Reading two shader traces for the student: where a NaN first appeared, and the first
// variable (by GLSL name) whose value differs between the student's trace and the
// reference's, with a guess at the cause when the numbers suggest one ("not normalized?").
#pragma once
#include <string>
#include <vector>

#include "pipeline/grader/grade_result.hpp"

namespace pipette::grader {

// "phong.frag:23: `spec` is NaN (first NaN in the trace)", or "" when there is none.
std::string describeFirstNan(const std::vector<TraceStep>& trace);

// The first assignment, in the student's order, whose value differs beyond `tolerance` from
// the reference's assignment of the same name (the n-th with the n-th), as
// "`halfway` differs at phong.frag:23: expected vec3(0.38, 0.67, 0.64), got vec3(0.71, 1.25,
// 1.19): not normalized?", or "" when all shared variables agree.
std::string describeFirstDifference(const std::vector<TraceStep>& student, const std::vector<TraceStep>& reference,
                                    float tolerance = 1e-3f);

// The numbers in a GLSL-formatted value: "vec3(0.5, 1, -2)" -> {0.5, 1, -2}; "true" -> {1}.
std::vector<double> parseGlslValue(const std::string& value);

// A guess at why `got` differs from `expected`: "not normalized?", "negated?", "scaled by
// 2.00?", "components swapped?", or "".
std::string guessCause(const std::vector<double>& expected, const std::vector<double>& got);

// The trace as text: one line per step, "phong.frag:23  halfway = vec3(...)".
std::string formatTrace(const std::vector<TraceStep>& trace, size_t maxLines = 60);

}  // namespace pipette::grader
