#pragma once
/// \file parallel_tasks.h
/// \brief A few coarse tasks of uneven size (chunks of a file) shared out between threads as they free up.

#include <cstddef>
#include <exception>

#include "spacecurve/common/parallel.h"

namespace spacecurve {

/// \brief `task(i)` for every `i` in `[0, n)`, handed out one at a time to `num_threads` threads (0: OpenMP's
/// default). Unlike parallelFor it is parallel for any `n > 1`: meant for a few hundred tasks of at least
/// tens of microseconds each. `task` must write only its own outputs; the exception of the smallest `i`
/// is rethrown after the loop.
template <class F>
void parallelTasks(std::size_t n, int num_threads, F&& task) {
  const int threads = std::max(1, std::min<int>(resolveThreads(num_threads), static_cast<int>(std::max<std::size_t>(n, 1))));
  std::exception_ptr first;
  std::size_t first_index = n;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) if (threads > 1)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    try {
      task(static_cast<std::size_t>(i));
    } catch (...) {
#pragma omp critical(spacecurve_parallel_tasks)
      if (static_cast<std::size_t>(i) < first_index) {
        first_index = static_cast<std::size_t>(i);
        first = std::current_exception();
      }
    }
  }
  if (first) std::rethrow_exception(first);
}

}  // namespace spacecurve
