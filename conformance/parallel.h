// fn(i) for i in [0, n), interleaved over the hardware threads (at most 8): the interval
// reference is the expensive part of check, properties and compare alike.
#pragma once
#include <algorithm>
#include <cstddef>
#include <ctime>
#include <thread>
#include <vector>

namespace brdfgen::conformance {

// The calling thread's CPU time in seconds.
inline double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// parallelFor's work, returning the CPU time its workers spent in fn: each worker's own
// thread time, so not the time of other threads of the process running beside it (check's
// vector generation and device threads overlap its judge).
template <class Fn>
double parallelForCpu(size_t n, Fn&& fn) {
  const unsigned workers = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  std::vector<double> cpu(workers, 0.0);
  auto work = [&](unsigned w) {
    const double t0 = threadCpuSeconds();
    for (size_t i = w; i < n; i += workers) fn(i);
    cpu[w] = threadCpuSeconds() - t0;
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
  double total = 0;
  for (double c : cpu) total += c;
  return total;
}
template <class Fn>
void parallelFor(size_t n, Fn&& fn) {
  parallelForCpu(n, fn);
}

}  // namespace brdfgen::conformance
