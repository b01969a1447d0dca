#pragma once
/// A compute-bound probe of how much of the second core the machine gives right now: the
/// same fixed floating-point work (independent multiply-add chains, no memory traffic) on 1
/// and on 2 OpenMP threads. On two free cores the ratio is 2.0; a host that takes part of a
/// core (another virtual machine, a build) lowers it. bench runs it in every round, so a low
/// 2-thread speed-up of a case can be told apart from a machine that was not giving 2 cores.
namespace geo::bench {

/// Best 1-thread time / best 2-thread time of three alternating passes (about 50 ms in all).
double cpu_two_thread_speedup();

}  // namespace geo::bench
