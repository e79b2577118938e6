// fn(i) for i in [0, n), interleaved over the hardware threads (at most 8): the interval
// reference is the expensive part of check, properties and compare alike.
#pragma once
#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace brdfgen::conformance {

template <class Fn>
void parallelFor(size_t n, Fn&& fn) {
  const unsigned workers = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  auto work = [&](unsigned w) {
    for (size_t i = w; i < n; i += workers) fn(i);
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
}

}  // namespace brdfgen::conformance
