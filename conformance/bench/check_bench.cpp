// check/cpu-per-vector-vs-native/<preset>: `brdfgen check` as a user runs it (runCheck on the
// default device, glsl fp32, the random category), its process CPU time (every thread's, the
// driver's too: getrusage) at 10^4 and at 10^6 vectors, so that the difference over the 990 000
// extra vectors is the CPU one more vector costs; beside it, in the same run, the same BRDF in
// plain float (ref::brdf_direct<F32>) on one thread over 65536 random vectors. Counters:
//   cpu_per_vector_ns   process CPU per extra vector
//   native_ns           plain float per vector, one thread (thread CPU time)
//   cpu_over_native     their ratio (docs/performance.md's target: <= 10)
//   wall_over_device    the 10^6 check's wall time over the device time it reports (target <= 3)
//   certified           the share of the 10^6 vectors the filter decided without their interval
//   full_judge_*        the same figures with --full-judge (every vector's interval), in the same run
//   generation_s, device_s, judge_s, judge_cpu_s, wall_s   the 10^6 check's stages (check --timing)
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <string>
#include <vector>

#include "conformance/bench/native_inputs.h"  // before brdf_direct.h: F32's vocabulary
#include "conformance/bench/search_bench.h"
#include "conformance/check/check.h"
#include "conformance/parallel.h"
#include "model/brdf_direct.h"
#include "model/presets.h"
#include "model/terms.h"

namespace brdfgen::bench {
namespace {

double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}

conformance::CheckRequest request(const std::string& preset, uint64_t vectors, bool fullJudge = false) {
  conformance::CheckRequest r;
  r.fullJudge = fullJudge;
  r.key = presetKey(preset);
  r.label = preset;
  r.lang = Language::glsl;
  r.precision = Precision::fp32;
  r.selection.categories = {vectors::categoryIndex("random")};
  r.selection.randomCount = vectors;
  return r;
}

// Plain float, one thread, over the first 65536 random vectors: ns per vector (thread CPU time).
double nativeNs(const std::string& preset) {
  const VariantKey key = presetKey(preset);
  const TermPlan plan = planFor(key);
  vectors::Selection s;
  s.categories = {vectors::categoryIndex("random")};
  s.randomCount = 65536;
  std::vector<vectors::BrdfInput> in(s.randomCount);
  std::vector<uint8_t> cat(s.randomCount);
  vectors::VectorStream(s).next(in, cat);
  std::vector<float> out(3 * in.size());
  const int rounds = 8;
  const double t0 = conformance::threadCpuSeconds();
  for (int r = 0; r < rounds; ++r) {
    for (size_t i = 0; i < in.size(); ++i) {
      const auto c = ref::brdf_direct(plan, key, ref::toF32(in[i]));
      out[3 * i] = c.x.v;
      out[3 * i + 1] = c.y.v;
      out[3 * i + 2] = c.z.v;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  return (conformance::threadCpuSeconds() - t0) * 1e9 / (rounds * static_cast<double>(in.size()));
}

void CheckCpu(benchmark::State& state, std::string preset) {
  std::string why;
  backends::Backend* backend = device(&why);
  if (!backend) {
    state.SkipWithError(("no Vulkan device: " + why).c_str());
    return;
  }
  constexpr uint64_t kSmall = 10000, kLarge = 1000000;
  double perVector = 0, wallOverDevice = 0, native = 0, perVectorFull = 0;
  conformance::CheckResult large, fullLarge;
  for (auto _ : state) {
    conformance::runCheck(request(preset, kSmall), *backend);  // the pipeline's one-time start-up
    const double c0 = processCpuSeconds();
    conformance::runCheck(request(preset, kSmall), *backend);
    const double c1 = processCpuSeconds();
    large = conformance::runCheck(request(preset, kLarge), *backend);
    const double c2 = processCpuSeconds();
    perVector = ((c2 - c1) - (c1 - c0)) * 1e9 / static_cast<double>(kLarge - kSmall);
    wallOverDevice = large.deviceSeconds > 0 ? large.wallSeconds / large.deviceSeconds : 0;
    native = nativeNs(preset);
    // the same with --full-judge (every vector's interval), side by side
    const double f0 = processCpuSeconds();
    conformance::runCheck(request(preset, kSmall, true), *backend);
    const double f1 = processCpuSeconds();
    fullLarge = conformance::runCheck(request(preset, kLarge, true), *backend);
    const double f2 = processCpuSeconds();
    perVectorFull = ((f2 - f1) - (f1 - f0)) * 1e9 / static_cast<double>(kLarge - kSmall);
  }
  state.counters["full_judge_cpu_per_vector_ns"] = perVectorFull;
  state.counters["full_judge_over_native"] = perVectorFull / native;
  state.counters["full_judge_wall_over_device"] =
      fullLarge.deviceSeconds > 0 ? fullLarge.wallSeconds / fullLarge.deviceSeconds : 0;
  state.counters["certified"] =
      static_cast<double>(large.total.certified) / static_cast<double>(std::max<uint64_t>(large.total.vectors, 1));
  state.counters["cpu_per_vector_ns"] = perVector;
  state.counters["native_ns"] = native;
  state.counters["cpu_over_native"] = perVector / native;
  state.counters["wall_over_device"] = wallOverDevice;
  // the vectors' part of the wall (without the setup: the include compiled and loaded) against the device
  state.counters["vectors_wall_over_device"] =
      large.deviceSeconds > 0 ? (large.wallSeconds - large.setupSeconds) / large.deviceSeconds : 0;
  state.counters["setup_s"] = large.setupSeconds;
  state.counters["generation_s"] = large.generationSeconds;
  state.counters["device_s"] = large.deviceSeconds;
  state.counters["judge_s"] = large.judgeSeconds;
  state.counters["judge_cpu_s"] = large.judgeCpuSeconds;
  state.counters["wall_s"] = large.wallSeconds;
}

}  // namespace

void registerCheckBenchmarks() {
  for (const auto& p : presets())
    benchmark::RegisterBenchmark(("check/cpu-per-vector-vs-native/" + std::string(p.name)).c_str(), CheckCpu,
                                 std::string(p.name))
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1)
        ->Repetitions(3)
        ->ReportAggregatesOnly(true);
}

}  // namespace brdfgen::bench
