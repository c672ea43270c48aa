// The threads of the parallel loops (OpenMP; without it, one): how many a parallel region may have (OpenMP's
// count: OMP_NUM_THREADS, else every core, unless setThreads changed it), and which one is running. The
// results of the loops never depend on either (see fluid_solver.hpp, "Threads"); the index only picks a
// thread's scratch memory.
#pragma once

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demsph::sph {

/// The most threads a parallel region started now may have [-].
inline int maxThreads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

/// The index of the calling thread in its parallel region, 0 … maxThreads() − 1 (0 outside one) [-].
inline int threadIndex() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

/// Use `n` threads (n >= 1) in the parallel regions started from now on; n <= 0 leaves the count alone [-].
inline void setThreads(int n) {
#ifdef _OPENMP
  if (n > 0) omp_set_num_threads(n);
#else
  (void)n;
#endif
}

/// setThreads(n) for a scope, then the count before it again.
class ScopedThreads {
 public:
  explicit ScopedThreads(int n) : before_(maxThreads()) { setThreads(n); }
  ~ScopedThreads() { setThreads(before_); }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;

 private:
  int before_;
};

}  // namespace demsph::sph
