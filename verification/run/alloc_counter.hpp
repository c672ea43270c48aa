// Heap accounting for the "model only what a scene requires" measurements (issue 7): alloc_counter.cpp
// replaces the global operator new and delete of the executable it is linked into, so that every allocation
// through them (std containers, make_unique, ...) is counted. Eigen's aligned allocations of dynamic-size
// matrices go through malloc and are not counted; demsph's state is std::vector of fixed-size vectors.
// The counters are atomic: allocations on the solver's OpenMP threads count too.
#pragma once

#include <cstddef>

namespace demsph::verification {

struct HeapStats {
  std::size_t live = 0;         ///< bytes allocated and not yet freed [B]
  std::size_t peak = 0;         ///< the largest `live` since the last resetPeak [B]
  std::size_t allocations = 0;  ///< calls to operator new since the last resetPeak [-]
};

/// The counters now.
HeapStats heapStats();

/// Start a measurement: peak = live, allocations = 0.
void resetPeak();

/// What a call of `f` adds to the heap at its most: peak − live at the start [B], and its allocations.
template <class F>
HeapStats measureHeap(F&& f) {
  resetPeak();
  const std::size_t before = heapStats().live;
  f();
  HeapStats out = heapStats();
  out.peak -= before;
  out.live -= before;
  return out;
}

}  // namespace demsph::verification
