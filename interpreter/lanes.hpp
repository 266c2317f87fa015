// Batch width and lane masks. A batch runs kLanes invocations in lockstep; fragment
// batches are kLanes/4 quads, each quad laid out as lanes 0 1 / 2 3 (lanes 2,3 one row up in y).
#pragma once
#include <cstddef>
#include <cstdint>

namespace pipette::interp {

// size_t, so that lane indexing (c * kLanes + l) cannot wrap and loops vectorize as contiguous.
constexpr size_t kLanes = 32;
constexpr uint32_t kQuadsPerBatch = static_cast<uint32_t>(kLanes / 4);

// One bit per lane; bit i is lane i.
using LaneMask = uint32_t;
constexpr LaneMask kAllLanes = (kLanes == 32) ? ~0u : ((1u << kLanes) - 1u);

inline bool laneIn(LaneMask m, uint32_t lane) { return (m >> lane) & 1u; }

}  // namespace pipette::interp
