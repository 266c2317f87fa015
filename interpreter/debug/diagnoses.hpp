// The recording's diagnoses in words, as the REPL, the trace and DAP show them: where a NaN or
// an infinity was first made and from what, reads of variables never written, branches where
// the quad's lanes went different ways, derivatives taken while quad lanes were elsewhere.
#pragma once
#include <string>

#include "interpreter/debug/recording.hpp"

namespace pipette::interp::debug {

// "t.frag:14" for a Module::lines index ("" without line information).
std::string describeLine(const Module& m, uint32_t line);

// "t.frag:14: normalize(n) made vec3(nan, nan, nan) from n = vec3(0.0, 0.0, 0.0)"
std::string describe(const LaneRecording& r, const NanOrigin& origin);
// "t.frag:9: q is read before anything was written to it"
std::string describe(const LaneRecording& r, const UnsetRead& read);
// "t.frag:12: the quad's lanes went different ways: lanes 0, 2 true; lanes 1, 3 false"
std::string describe(const Recording& r, const DivergenceNote& note);
// "t.frag:20: dFdx ran while lane 1 of the quad was not running it: ..."
std::string describe(const LaneRecording& r, const DerivativeNote& note);

}  // namespace pipette::interp::debug
