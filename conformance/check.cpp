#include "conformance/check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include <fmt/format.h>

#include "gen/emitter.h"
#include "gen/terms.h"

namespace brdfgen::conformance {
namespace {

void add(CategoryTally& t, const Judgement& j) {
  ++t.vectors;
  if (j.verdict == Verdict::pass) ++t.pass;
  if (j.verdict == Verdict::warn) ++t.warn;
  if (j.verdict == Verdict::fail) ++t.fail;
  t.deviceNonFinite += j.deviceNonFinite;
  t.modelNonFinite += j.modelNonFinite;
  t.unbounded += j.unbounded;
  // Error statistics only where both sides are numbers: non-finite ones are counted above.
  if (std::isfinite(j.relError)) {
    t.maxRelError = std::max(t.maxRelError, j.relError);
    t.sumRelError += j.relError;
  }
  if (std::isfinite(j.ulpError)) t.maxUlpError = std::max(t.maxUlpError, j.ulpError);
}

void merge(CategoryTally& into, const CategoryTally& t) {
  into.vectors += t.vectors;
  into.pass += t.pass;
  into.warn += t.warn;
  into.fail += t.fail;
  into.deviceNonFinite += t.deviceNonFinite;
  into.modelNonFinite += t.modelNonFinite;
  into.unbounded += t.unbounded;
  into.maxRelError = std::max(into.maxRelError, t.maxRelError);
  into.sumRelError += t.sumRelError;
  into.maxUlpError = std::max(into.maxUlpError, t.maxUlpError);
}

}  // namespace

CheckResult runCheck(const CheckRequest& req, backends::Backend& backend,
                     const std::function<void(uint64_t, uint64_t)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  CheckResult result;
  result.label = req.label;
  result.key = req.key.str();
  result.lang = std::string(name(req.lang));
  result.precision = std::string(name(req.precision));
  result.device = backend.device();

  const std::string include =
      req.includeText.empty() ? emitInclude(req.key, {req.lang, req.precision, req.label}).text
                              : req.includeText;
  const std::string kernelLabel =
      fmt::format("{} ({}, {})", req.label.empty() ? "variant" : req.label, result.lang, result.precision);
  auto program = backend.load(buildCheckKernel(include, req.lang, req.precision, req.api, kernelLabel));

  const TermPlan plan = planFor(req.key);
  const ref::Format format = req.precision == Precision::fp16 ? ref::Format::fp16 : ref::Format::fp32;
  const auto& cats = vectors::categories();
  std::vector<CategoryTally> tallies(cats.size());
  for (size_t c = 0; c < cats.size(); ++c) tallies[c].category = std::string(cats[c].name);
  std::vector<uint64_t> indexInCategory(cats.size(), 0);

  vectors::VectorStream stream(req.selection);
  std::vector<vectors::BrdfInput> inputs(req.chunk);
  std::vector<uint8_t> category(req.chunk);
  std::vector<float> outputs(req.chunk * vectors::kOutputFloats);
  std::vector<Judgement> judgements(req.chunk);
  const unsigned workers = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  uint64_t done = 0;

  while (size_t n = stream.next(inputs, category)) {
    for (size_t i = 0; i < n; ++i) inputs[i] = roundInput(inputs[i], format);
    const double ns = program->run(
        std::span<const float>(&inputs[0].n[0], n * vectors::kInputFloats),
        std::span<float>(outputs.data(), n * vectors::kOutputFloats), static_cast<uint32_t>(n));
    if (ns > 0) result.deviceSeconds += ns * 1e-9;
    // The reference is the expensive part (two interval evaluations per miss): share it.
    auto work = [&](unsigned w) {
      for (size_t i = w; i < n; i += workers)
        judgements[i] = judge(plan, req.key, format, inputs[i], &outputs[i * vectors::kOutputFloats]);
    };
    std::vector<std::thread> pool;
    for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
    work(0);
    for (auto& t : pool) t.join();
    for (size_t i = 0; i < n; ++i) {
      const uint8_t c = category[i];
      add(tallies[c], judgements[i]);
      const uint64_t index = indexInCategory[c]++;
      if (judgements[i].verdict == Verdict::fail && result.failures.size() < req.keepFailures)
        result.failures.push_back({tallies[c].category, index, inputs[i], judgements[i]});
    }
    done += n;
    if (progress) progress(done, stream.total());
  }
  for (size_t c : req.selection.categories) {
    result.categories.push_back(tallies[c]);
    merge(result.total, tallies[c]);
  }
  result.total.category = "all";
  result.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace brdfgen::conformance
