// Heap accounting of the benchmark binary (bench/alloc_counter.cpp replaces operator new/delete).
// Over-aligned allocations (operator new with std::align_val_t) are not counted; the engine makes
// none.
#pragma once

namespace meshsmooth::bench {
long long heap_live_bytes();  ///< bytes allocated and not yet freed
long long heap_peak_bytes();  ///< largest heap_live_bytes() since the last reset_heap_peak()
void reset_heap_peak();       ///< peak := live
}  // namespace meshsmooth::bench
