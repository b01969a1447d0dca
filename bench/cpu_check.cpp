#include "bench/cpu_check.hpp"

#include <algorithm>

#include "bench/timer.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace geo::bench {

namespace {

/// `iterations` steps of 8 independent chains a = a * b + c per thread, the work split over
/// `threads` threads; returns the seconds.
double chains(long iterations, int threads, volatile double& sink) {
  const auto t0 = Clock::now();
  double total = 0.0;
#pragma omp parallel num_threads(threads) reduction(+ : total)
  {
#ifdef _OPENMP
    const int nt = omp_get_num_threads();
#else
    const int nt = 1;
#endif
    double a[8];
    for (int k = 0; k < 8; ++k) a[k] = 1.0 + 1e-3 * k;
    const long n = iterations / nt;
    for (long i = 0; i < n; ++i)
      for (int k = 0; k < 8; ++k) a[k] = a[k] * 0.999999 + 1e-7;
    for (int k = 0; k < 8; ++k) total += a[k];
  }
  sink = sink + total;
  return seconds_since(t0);
}

}  // namespace

double cpu_two_thread_speedup() {
  volatile double sink = 0.0;
  constexpr long kIterations = 2000000;  // about 10 ms on one core here
  chains(kIterations / 4, 2, sink);      // wakes the second thread
  double one = 1e300, two = 1e300;
  for (int rep = 0; rep < 3; ++rep) {  // best of three: a core's clock-up is not the machine
    one = std::min(one, chains(kIterations, 1, sink));
    two = std::min(two, chains(kIterations, 2, sink));
  }
  return one / two;
}

}  // namespace geo::bench
