#include "conformance/check/compile_matrix.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <thread>

#include "conformance/kernel/kernel.h"
#include "gen/emitter.h"
#include "model/error.h"

namespace brdfgen::conformance {

std::vector<Target> allTargets() {
  return {{Language::glsl, Precision::fp32},
          {Language::glsl, Precision::fp16},
          {Language::hlsl, Precision::fp32},
          {Language::hlsl, Precision::fp16}};
}

std::vector<uint32_t> compileVariant(const VariantKey& key, Target t) {
  const Emitted e = emitInclude(key, {t.lang, t.precision, ""});
  return buildCheckKernel(e.text, t.lang, t.precision, Api::vulkan, "variant." + std::string(name(t.lang))).spirv;
}

CompileSummary compileKeys(const std::vector<VariantKey>& keys, const std::vector<Target>& targets, unsigned threads,
                           const std::function<void(size_t, size_t)>& progress) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  CompileSummary summary;
  summary.shaders = keys.size() * targets.size();
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::clamp<size_t>(threads, 1, std::max<size_t>(summary.shaders, 1)));
  summary.threads = threads;

  // Each job's message lands in its own slot: no locking, failures come out in job order.
  std::vector<std::string> messages(summary.shaders);
  std::vector<uint8_t> failed(summary.shaders, 0);
  std::atomic<size_t> next{0}, done{0};
  auto run = [&](size_t i) {
    try {
      compileVariant(keys[i / targets.size()], targets[i % targets.size()]);
    } catch (const UserError& e) {
      failed[i] = 1;
      messages[i] = e.what();
    } catch (const std::exception& e) {  // e.g. a term row whose template is missing
      failed[i] = 1;
      messages[i] = std::string("internal error: ") + e.what();
    }
    done.fetch_add(1, std::memory_order_release);
  };
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(1, std::memory_order_relaxed)) < summary.shaders;) run(i);
  };
  // The first job runs alone, so that the process-wide state it initializes on first use
  // (glslang's InitializeProcess and built-in symbol tables, the embedded template table)
  // is built before any other thread starts.
  if (summary.shaders > 0) {
    next = 1;
    run(0);
  }
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
  if (progress)
    while (done.load(std::memory_order_acquire) < summary.shaders) {
      progress(done.load(std::memory_order_acquire), summary.shaders);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  for (auto& t : pool) t.join();
  for (size_t i = 0; i < summary.shaders; ++i)
    if (failed[i]) summary.failures.push_back({keys[i / targets.size()], targets[i % targets.size()], messages[i]});
  summary.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return summary;
}

}  // namespace brdfgen::conformance
