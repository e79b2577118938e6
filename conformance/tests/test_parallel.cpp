// conformance/parallel.h: parallelFor visits every index once, and parallelForCpu returns the
// CPU time of its own workers, summed over them, and not that of other threads of the process
// running meanwhile (check --timing's judge CPU: the generation and device threads run beside
// the judge).
#include "conformance/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace brdfgen {
namespace {

using conformance::parallelFor;
using conformance::parallelForCpu;
using conformance::threadCpuSeconds;

TEST(Parallel, EveryIndexOnce) {
  std::vector<std::atomic<int>> seen(1000);
  parallelFor(seen.size(), [&](size_t i) { ++seen[i]; });
  for (size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i].load(), 1) << i;
}

// Each index burns 30 ms of its own thread's CPU (measured in CPU time, not wall time, so the
// machine's load does not matter): the sum over the workers is at least 4 x 30 ms, whichever
// worker ran which index. Counting only the calling thread gives at most half of it on two
// workers or more.
TEST(Parallel, CpuIsSummedOverTheWorkers) {
  const double cpu = parallelForCpu(4, [](size_t) {
    const double t0 = threadCpuSeconds();
    volatile double x = 0;
    while (threadCpuSeconds() - t0 < 0.030) x = x + 1;
  });
  EXPECT_GE(cpu, 4 * 0.030);
}

// The workers sleep (no CPU) while another thread of the process spins: their own time is
// thread start-up and two sleep calls each, well under 20 ms. The process's CPU time over the
// same span, what check counted before, includes the spinning thread's (about the 100 ms the
// workers sleep, wherever the spinner gets a core).
TEST(Parallel, CpuIsNotOtherThreads) {
  std::atomic<bool> stop{false};
  std::thread spinner([&] {
    volatile double x = 0;
    while (!stop.load(std::memory_order_relaxed)) x = x + 1;
  });
  const double cpu = parallelForCpu(2, [](size_t) { std::this_thread::sleep_for(std::chrono::milliseconds(100)); });
  stop = true;
  spinner.join();
  EXPECT_LT(cpu, 0.020);
}

}  // namespace
}  // namespace brdfgen
