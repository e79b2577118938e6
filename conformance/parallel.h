// fn(i) for i in [0, n) over the hardware threads (at most 8): the interval reference is the
// expensive part of check, properties and compare alike.
#pragma once
#include <algorithm>
#include <atomic>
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
// vector generation and device threads overlap its judge). Each worker takes the next indices
// when it is free, so a worker that other threads of the process delay (check's device and vector
// threads share the cores with its judge) takes fewer, and none waits for a fixed share of a
// slower one. (fn(i) writes only i's own results: the order the workers take them in does not
// change them.)
template <class Fn>
double parallelForCpu(size_t n, Fn&& fn) {
  const unsigned workers =
      static_cast<unsigned>(std::max<size_t>(1, std::min<size_t>({8, std::thread::hardware_concurrency(), n})));
  std::vector<double> cpu(workers, 0.0);
  // runs of `grain` indices, about 64 a worker: few enough that taking one costs nothing beside
  // fn, many enough that the workers finish together
  const size_t grain = std::max<size_t>(1, n / (64 * size_t{workers}));
  std::atomic<size_t> next{0};
  auto work = [&](unsigned w) {
    const double t0 = threadCpuSeconds();
    for (size_t first; (first = next.fetch_add(grain, std::memory_order_relaxed)) < n;)
      for (size_t i = first, end = std::min(n, first + grain); i < end; ++i) fn(i);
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
