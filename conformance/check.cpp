#include "conformance/check.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "conformance/parallel.h"
#include "conformance/reference_kernel.h"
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

struct PathRun::State {
  CheckRequest req;
  backends::Backend* backend;
  std::unique_ptr<backends::Program> program;
  TermPlan plan;
  ref::Format format;
  CheckResult result;
  std::vector<CategoryTally> tallies;
  std::vector<uint64_t> indexInCategory;
  std::vector<Judgement> judgements;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
};

PathRun::PathRun(const CheckRequest& req, backends::Backend& backend) : s_(std::make_unique<State>()) {
  State& s = *s_;
  s.req = req;
  s.req.key = resolvedFor(req.key, req.precision);  // clamp=auto's number for this precision
  s.backend = &backend;
  s.result.label = req.label;
  s.result.key = req.key.str();
  s.result.lang = std::string(name(req.lang));
  s.result.precision = std::string(name(req.precision));
  s.result.device = backend.device();
  const std::string include =
      req.includeText.empty() ? emitInclude(req.key, {req.lang, req.precision, req.label}).text : req.includeText;
  const std::string kernelLabel =
      fmt::format("{} ({}, {})", req.label.empty() ? "variant" : req.label, s.result.lang, s.result.precision);
  s.program = backend.load(req.api == Api::cpu ? referenceKernel(s.req.key, req.precision, kernelLabel)
                                               : buildCheckKernel(include, req.lang, req.precision, req.api, kernelLabel,
                                                                  req.includeText.empty() || !req.includeOrigin
                                                                      ? nullptr
                                                                      : &*req.includeOrigin));
  s.plan = planFor(s.req.key);
  s.format = req.precision == Precision::fp16 ? ref::Format::fp16 : ref::Format::fp32;
  const auto& cats = vectors::categories();
  s.tallies.resize(cats.size());
  for (size_t c = 0; c < cats.size(); ++c) s.tallies[c].category = std::string(cats[c].name);
  s.indexInCategory.assign(cats.size(), 0);
}

PathRun::~PathRun() = default;
PathRun::PathRun(PathRun&&) noexcept = default;

void PathRun::process(std::span<const vectors::BrdfInput> inputs, std::span<const uint8_t> category,
                      std::span<float> outputs) {
  State& s = *s_;
  const size_t n = inputs.size();
  const double ns = s.program->run(std::span<const float>(&inputs[0].n[0], n * vectors::kInputFloats),
                                   outputs.first(n * vectors::kOutputFloats), static_cast<uint32_t>(n));
  if (ns > 0) s.result.deviceSeconds += ns * 1e-9;
  judgeAll(inputs, category, outputs.data());
}

std::span<vectors::BrdfInput> PathRun::inputSpace(size_t n) {
  const std::span<float> floats = s_->program->mapInput(n * vectors::kInputFloats);
  return {reinterpret_cast<vectors::BrdfInput*>(floats.data()), n};
}

void PathRun::processMapped(size_t n, std::span<const uint8_t> category) {
  State& s = *s_;
  // The inputs stay where the caller wrote them (the same size never moves the buffer).
  const std::span<float> floats = s.program->mapInput(n * vectors::kInputFloats);
  double ns = 0;
  const auto out = s.program->runMapped(static_cast<uint32_t>(n), n * vectors::kOutputFloats, ns);
  if (ns > 0) s.result.deviceSeconds += ns * 1e-9;
  judgeAll({reinterpret_cast<const vectors::BrdfInput*>(floats.data()), n}, category, out.data());
}

void PathRun::judgeAll(std::span<const vectors::BrdfInput> inputs, std::span<const uint8_t> category,
                       const float* outputs) {
  State& s = *s_;
  const size_t n = inputs.size();
  // The reference is the expensive part (two interval evaluations per miss): share it.
  s.judgements.resize(n);
  parallelFor(n, [&](size_t i) {
    s.judgements[i] = judge(s.plan, s.req.key, s.format, inputs[i], &outputs[i * vectors::kOutputFloats]);
  });
  for (size_t i = 0; i < n; ++i) {
    const uint8_t c = category[i];
    add(s.tallies[c], s.judgements[i]);
    const uint64_t index = s.indexInCategory[c]++;
    if (s.judgements[i].verdict == Verdict::fail && s.result.failures.size() < s.req.keepFailures)
      s.result.failures.push_back({s.tallies[c].category, index, inputs[i], s.judgements[i]});
  }
}

CheckResult PathRun::finish() {
  State& s = *s_;
  for (size_t c : s.req.selection.categories) {
    s.result.categories.push_back(s.tallies[c]);
    merge(s.result.total, s.tallies[c]);
  }
  s.result.total.category = "all";
  s.result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - s.t0).count();
  return std::move(s.result);
}

namespace {

// Rounds a chunk to the format and hands it to every path.
template <class Each>
void streamChunks(const CheckRequest& req, const ProgressFn& progress, Each&& each) {
  const ref::Format format = req.precision == Precision::fp16 ? ref::Format::fp16 : ref::Format::fp32;
  vectors::VectorStream stream(req.selection);
  std::vector<vectors::BrdfInput> inputs(req.chunk);
  std::vector<uint8_t> category(req.chunk);
  uint64_t done = 0;
  while (size_t n = stream.next(inputs, category)) {
    for (size_t i = 0; i < n; ++i) inputs[i] = roundInput(inputs[i], format);
    each(std::span<const vectors::BrdfInput>(inputs.data(), n), std::span<const uint8_t>(category.data(), n));
    done += n;
    if (progress) progress(done, stream.total());
  }
}

}  // namespace

// One path: the vectors are generated straight into the device's input memory and judged
// where the device wrote its outputs, so the harness copies nothing (docs/performance.md).
CheckResult runCheck(const CheckRequest& req, backends::Backend& backend, const ProgressFn& progress) {
  PathRun path(req, backend);
  const ref::Format format = req.precision == Precision::fp16 ? ref::Format::fp16 : ref::Format::fp32;
  vectors::VectorStream stream(req.selection);
  std::vector<uint8_t> category(req.chunk);
  uint64_t done = 0;
  while (true) {
    const std::span<vectors::BrdfInput> inputs = path.inputSpace(req.chunk);
    const size_t n = stream.next(inputs, category);
    if (n == 0) break;
    for (size_t i = 0; i < n; ++i) inputs[i] = roundInput(inputs[i], format);
    path.processMapped(n, std::span<const uint8_t>(category.data(), n));
    done += n;
    if (progress) progress(done, stream.total());
  }
  return path.finish();
}

CrossResult runCross(const std::vector<CheckRequest>& requests, const std::vector<backends::Backend*>& backends,
                     const ProgressFn& progress) {
  CrossResult out;
  if (requests.empty()) return out;
  const CheckRequest& first = requests.front();
  const ref::Format format = first.precision == Precision::fp16 ? ref::Format::fp16 : ref::Format::fp32;
  std::vector<PathRun> paths;
  for (size_t p = 0; p < requests.size(); ++p) paths.emplace_back(requests[p], *backends[p]);
  std::vector<std::vector<float>> outputs(paths.size(), std::vector<float>(first.chunk * vectors::kOutputFloats));
  std::vector<double> worst(vectors::categories().size(), 0.0);
  streamChunks(first, progress, [&](auto inputs, auto categories) {
    for (size_t p = 0; p < paths.size(); ++p) paths[p].process(inputs, categories, outputs[p]);
    for (size_t i = 0; i < inputs.size(); ++i)
      for (size_t a = 0; a < paths.size(); ++a)
        for (size_t b = a + 1; b < paths.size(); ++b)
          for (uint32_t c = 0; c < vectors::kOutputFloats; ++c) {
            const float x = outputs[a][i * 3 + c], y = outputs[b][i * 3 + c];
            if (!std::isfinite(x) || !std::isfinite(y)) continue;
            worst[categories[i]] = std::max(worst[categories[i]], ref::ulpDistance(x, y, format));
          }
  });
  double all = 0;
  for (size_t c : first.selection.categories) {
    out.maxDisagreementUlps.emplace_back(std::string(vectors::categories()[c].name), worst[c]);
    all = std::max(all, worst[c]);
  }
  out.maxDisagreementUlps.emplace_back("all", all);
  for (auto& p : paths) out.paths.push_back(p.finish());
  return out;
}

}  // namespace brdfgen::conformance
