// A TestOutcome as bytes and back, images included (8-bit RGBA), for the trip from a
// sandboxed child to the grader (CBOR through nlohmann-json).
#pragma once
#include <string>

#include "pipeline/grader/grade_result.hpp"

namespace pipette::grader {

std::string outcomeToWire(const TestOutcome& outcome);
TestOutcome outcomeFromWire(const std::string& bytes);

}  // namespace pipette::grader
