// The OpenMP thread of the caller and the team size, 0 and 1 without OpenMP: for per-thread
// scratch in the parallel passes. Internal.
#pragma once
#ifdef _OPENMP
#include <omp.h>
#endif

namespace meshsmooth::detail {

inline int thread_index() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

inline int max_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

}  // namespace meshsmooth::detail
