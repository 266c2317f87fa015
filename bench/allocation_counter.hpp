// Counts heap allocations made through operator new (every C++ container and std::thread use
// it), so pipette-bench can report how many a steady-state frame makes: the target is none.
#pragma once
#include <cstdint>

namespace pipette::bench {

// Allocations since the process started, over all threads.
uint64_t allocationCount();

}  // namespace pipette::bench
