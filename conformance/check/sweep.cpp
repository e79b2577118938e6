#include "conformance/check/sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>

#include "model/error.h"

namespace brdfgen::conformance {

const char* name(SweepCheck::Status s) {
  switch (s) {
    case SweepCheck::Status::pass: return "pass";
    case SweepCheck::Status::fail: return "fail";
    case SweepCheck::Status::error: return "error";
  }
  return "?";
}

SweepResult runSweep(const SweepRequest& req, backends::Backend& backend,
                     const std::function<void(size_t, size_t)>& progress) {
  const size_t total = req.keys.size() * req.targets.size();
  SweepResult out;
  out.threads = std::max(1u, req.jobs);
  std::atomic<size_t> next{0};
  std::mutex mutex;
  size_t done = 0;
  std::map<size_t, SweepFailure> failures;  // by check index, so the kept ones are the first
  out.results.resize(total);
  const auto t0 = std::chrono::steady_clock::now();

  auto work = [&] {
    for (size_t i = next++; i < total; i = next++) {
      const VariantKey& key = req.keys[i / req.targets.size()];
      const Target& target = req.targets[i % req.targets.size()];
      CheckRequest check;
      check.key = key;
      check.label = "variant";
      check.lang = target.lang;
      check.precision = target.precision;
      check.api = req.api;
      check.selection = req.selection;
      check.keepFailures = 4;
      std::optional<CheckResult> result;
      std::string error;
      const auto start = std::chrono::steady_clock::now();
      try {
        result = runCheck(check, backend);
      } catch (const std::exception& e) {  // a compile or load failure is this key's result
        error = e.what();
      }
      SweepCheck& c = out.results[i];
      c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (result) {
        c.status = result->passed() ? SweepCheck::Status::pass : SweepCheck::Status::fail;
        c.vectors = result->total.vectors;
        c.pass = result->total.pass;
        c.warn = result->total.warn;
        c.fail = result->total.fail;
      } else {
        c.status = SweepCheck::Status::error;
        c.error = error;
      }
      std::lock_guard lock(mutex);
      ++done;
      ++out.checks;
      const bool failed = !result || !result->passed();
      if (result) {
        out.vectors += result->total.vectors;
        (failed ? out.failed : out.passed) += 1;
      } else {
        ++out.errors;
      }
      if (failed) {
        failures.emplace(i, SweepFailure{key, target, error, result ? std::move(*result) : CheckResult{}});
        if (failures.size() > req.keepFailures) failures.erase(std::prev(failures.end()));
      }
      if (progress) progress(done, total);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < out.threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto& [index, f] : failures) out.failures.push_back(std::move(f));
  return out;
}

}  // namespace brdfgen::conformance
