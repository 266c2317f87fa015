// The --trace JSON of a Capture: the whole execution of the chosen invocation for tools, the
// grader and editors. Schema in docs/debugging.md ("The trace"): stage, pixel or vertex,
// fragCoord, inputs, uniforms, outputs, written, fragments, steps (file, line, function,
// depth, kind, changes {name, type, before, after}), diagnoses and lineCounts.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "pipeline/debugger/capture.hpp"

namespace pipette::debugger {

nlohmann::json traceJson(const Capture& capture);
// Writes traceJson(capture) to `path` (indented); false with `error` naming the file.
bool writeTrace(const Capture& capture, const std::string& path, std::string& error);

}  // namespace pipette::debugger
