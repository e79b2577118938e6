// brdfgen_bench: Google Benchmark figures for docs/performance.md. Not part of ctest.
//   generator/...      emit; emit + compile + validate; emit + compile + validate + optimize
//   throughput/...     the check kernel on the device and ref::brdf_direct<F32> (native C++,
//                      float, 2 threads) over the same 65536 random vectors, in one benchmark,
//                      with the ratio; the compute-bound timing kernel beside them
//   reference/...      the CPU reference in double, and the check's interval judgement
//   judge/...          the model (double) and the judge over the same 65536 vectors, side by
//                      side in one benchmark, single-threaded CPU time: model_ns, judge_ns per
//                      vector and their ratio judge_over_model (median of 5 repetitions)
//   harness/...        Program::run's (copying) and runMapped's (zero-copy, what check uses)
//                      wall time against the device time they report
//   vectors/...        a category's vectors one at a time (Category::make) and in batches
//                      (vectors::fill), side by side, ns per vector (median of 5 repetitions)
//   pairwise/..., identify/...  the searches (search_bench.cpp)
//   check/...          `check` end to end: process CPU per extra vector against plain float on
//                      one thread, and wall against device time (check_bench.cpp)
// Every per-variant benchmark runs once per preset (presets() at run time).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "conformance/backends/select.h"
#include "conformance/backends/vulkan_backend.h"
#include "conformance/backends/wgsl/node_worker.h"
#include "conformance/bench/native_inputs.h"  // before brdf_direct.h: F32's vocabulary
#include "conformance/bench/search_bench.h"
#include "conformance/compare/timing_kernel.h"
#include "conformance/judge/judge_lanes.h"
#include "conformance/judge/test_hooks.h"
#include "conformance/judge/verdict.h"
#include "conformance/kernel/kernel.h"
#include "conformance/parallel.h"  // threadCpuSeconds: what the judge costs, whatever else the machine runs
#include "conformance/vectors/batch.h"
#include "conformance/vectors/random_batch.h"
#include "conformance/vectors/vectors.h"
#include "gen/compiler.h"
#include "gen/emitter.h"
#include "gen/pairwise.h"
#include "model/brdf_direct.h"
#include "model/precision.h"
#include "model/presets.h"
#include "model/terms.h"

namespace brdfgen::bench {

// The Vulkan device openVulkan("") picks (lavapipe where installed), or null with the reason.
backends::Backend* device(std::string* why) {
  static std::string error;
  static std::unique_ptr<backends::Backend> backend = [] {
    try {
      return backends::openVulkan("");
    } catch (const std::exception& e) {
      error = e.what();
      return std::unique_ptr<backends::Backend>();
    }
  }();
  *why = error;
  return backend.get();
}

namespace {

using conformance::threadCpuSeconds;

using Clock = std::chrono::steady_clock;
constexpr size_t kVectors = 65536;  // conformance::CheckRequest's chunk
constexpr unsigned kThreads = 2;

const std::vector<vectors::BrdfInput>& randomVectors() {
  static const std::vector<vectors::BrdfInput> v = [] {
    vectors::Selection s;
    s.categories = {vectors::categoryIndex("random")};
    s.randomCount = kVectors;
    std::vector<vectors::BrdfInput> out(kVectors);
    std::vector<uint8_t> cat(kVectors);
    vectors::VectorStream(s).next(out, cat);
    return out;
  }();
  return v;
}

CompileRequest checkRequest(const std::string& include) {
  const std::string name = "brdf_direct.glsl";
  CompileRequest req;
  req.source = conformance::checkKernelSource(Language::glsl, Precision::fp32, conformance::Api::vulkan, name);
  req.includes[name] = include;
  req.label = "bench";
  return req;
}

// ---- generator ------------------------------------------------------------------------------

void Emit(benchmark::State& state, std::string preset) {
  const VariantKey key = presetKey(preset);
  for (auto _ : state) benchmark::DoNotOptimize(emitInclude(key, {Language::glsl, Precision::fp32, preset}));
}

void EmitCompile(benchmark::State& state, std::string preset, bool optimizeToo) {
  const VariantKey key = presetKey(preset);
  compile(
      checkRequest(emitInclude(key, {Language::glsl, Precision::fp32, preset}).text));  // glslang's one-time start-up
  for (auto _ : state) {
    const auto include = emitInclude(key, {Language::glsl, Precision::fp32, preset}).text;
    auto words = compile(checkRequest(include)).words;  // compile() validates
    if (optimizeToo) words = optimize(words, preset);
    benchmark::DoNotOptimize(words);
  }
}

// ---- native C++ --------------------------------------------------------------------------------

using ref::toF32;

// ref::brdf_direct<F32> over every vector on kThreads threads; returns the seconds.
double runNative(const TermPlan& plan, const VariantKey& key, std::vector<float>& out) {
  const auto& in = randomVectors();
  const auto t0 = Clock::now();
  auto work = [&](unsigned w) {
    const size_t begin = in.size() * w / kThreads, end = in.size() * (w + 1) / kThreads;
    for (size_t i = begin; i < end; ++i) {
      const auto c = ref::brdf_direct(plan, key, toF32(in[i]));
      out[3 * i] = c.x.v;
      out[3 * i + 1] = c.y.v;
      out[3 * i + 2] = c.z.v;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < kThreads; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---- device vs native --------------------------------------------------------------------------

void Throughput(benchmark::State& state, std::string preset) {
  std::string why;
  backends::Backend* backend = device(&why);
  if (!backend) {
    state.SkipWithError(("no Vulkan device: " + why).c_str());
    return;
  }
  const VariantKey key = presetKey(preset);
  const TermPlan plan = planFor(key);
  const auto include = emitInclude(key, {Language::glsl, Precision::fp32, preset}).text;
  auto program = backend->load(
      conformance::buildCheckKernel(include, Language::glsl, Precision::fp32, conformance::Api::vulkan, preset));
  const auto& in = randomVectors();
  std::vector<float> deviceOut(3 * kVectors), nativeOut(3 * kVectors);
  const std::span<const float> input(&in[0].n[0], kVectors * vectors::kInputFloats);
  program->run(input, deviceOut, kVectors);  // warm-up
  double deviceSeconds = 0, nativeSeconds = 0;
  for (auto _ : state) {
    deviceSeconds += program->run(input, deviceOut, kVectors) * 1e-9;
    nativeSeconds += runNative(plan, key, nativeOut);
  }
  const double evals = double(kVectors) * double(state.iterations());
  state.counters["device_evals_per_s"] = evals / deviceSeconds;
  state.counters["native_evals_per_s"] = evals / nativeSeconds;
  state.counters["device_over_native"] = nativeSeconds / deviceSeconds;
}

// The compute-bound timing kernel of `compare` (64 evaluations per invocation, no loads).
void TimingKernel(benchmark::State& state, std::string preset) {
  std::string why;
  backends::Backend* backend = device(&why);
  if (!backend) {
    state.SkipWithError(("no Vulkan device: " + why).c_str());
    return;
  }
  const VariantKey key = presetKey(preset);
  const auto include = emitInclude(key, {Language::glsl, Precision::fp32, preset}).text;
  auto program = backend->load(compare::buildTimingKernel(include, Language::glsl, Precision::fp32, preset));
  const uint32_t invocations = kVectors / 4;
  program->time(invocations, invocations, 1);
  double ns = 0;
  for (auto _ : state) ns += program->time(invocations, invocations, 1)[0];
  state.counters["device_evals_per_s"] =
      double(invocations) * compare::kEvaluationsPerInvocation * double(state.iterations()) / (ns * 1e-9);
}

// ---- WGSL's compilers beside glslang -------------------------------------------------------------

// One iteration builds and loads each path's pipeline (the include, its kernel, the compiler, the
// device's pipeline) and runs kVectors through it, side by side: per-pipeline milliseconds and
// per-vector nanoseconds (the run's wall time, uploads and read-back included) of glslang (GLSL
// on Vulkan), naga (WGSL to SPIR-V on Vulkan) and Tint (WGSL in Dawn, on its GL ES adapter).
void WgslPaths(benchmark::State& state, std::string preset) {
  if (const std::string why = backends::wgsl::NodeWorker::unavailableReason(); !why.empty()) {
    state.SkipWithError(why.c_str());
    return;
  }
  std::string why;
  backends::Backend* vulkan = device(&why);
  if (!vulkan) {
    state.SkipWithError(("no Vulkan device: " + why).c_str());
    return;
  }
  static std::unique_ptr<backends::Backend> dawn = backends::openBackend("dawn", "");
  const VariantKey key = presetKey(preset);
  struct Path {
    const char* name;
    Language lang;
    backends::Backend* backend;
    conformance::Api api;
    double pipelineSeconds = 0, runSeconds = 0;
  };
  Path paths[] = {{"glslang", Language::glsl, vulkan, conformance::Api::vulkan},
                  {"naga", Language::wgsl, vulkan, conformance::Api::vulkan},
                  {"dawn", Language::wgsl, dawn.get(), conformance::Api::dawn}};
  const auto& in = randomVectors();
  const std::span<const float> input(&in[0].n[0], kVectors * vectors::kInputFloats);
  std::vector<float> out(3 * kVectors);
  for (auto _ : state)
    for (Path& p : paths) {
      const auto t0 = Clock::now();
      const auto include = emitInclude(key, {p.lang, Precision::fp32, preset}).text;
      auto program = p.backend->load(conformance::buildCheckKernel(include, p.lang, Precision::fp32, p.api, preset));
      const auto t1 = Clock::now();
      program->run(input, out, kVectors);
      p.pipelineSeconds += std::chrono::duration<double>(t1 - t0).count();
      p.runSeconds += std::chrono::duration<double>(Clock::now() - t1).count();
    }
  const double n = double(state.iterations());
  for (const Path& p : paths) {
    state.counters[std::string(p.name) + "_pipeline_ms"] = p.pipelineSeconds / n * 1e3;
    state.counters[std::string(p.name) + "_ns_per_vector"] = p.runSeconds / n / kVectors * 1e9;
  }
}

// ---- reference ---------------------------------------------------------------------------------

void ReferenceDouble(benchmark::State& state, std::string preset) {
  const VariantKey key = presetKey(preset);
  const TermPlan plan = planFor(key);
  const auto& in = randomVectors();
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(conformance::referenceValue(plan, key, in[i]));
    i = (i + 1) % in.size();
  }
  state.counters["vectors_per_s"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}

void ReferenceInterval(benchmark::State& state, std::string preset) {
  const VariantKey key = presetKey(preset);
  const TermPlan plan = planFor(key);
  const auto& in = randomVectors();
  size_t i = 0;
  for (auto _ : state) {
    // The device value is the model's, rounded: the judgement's usual (one-interval) path.
    const auto model = conformance::referenceValue(plan, key, in[i]);
    const float d[3] = {float(model[0]), float(model[1]), float(model[2])};
    benchmark::DoNotOptimize(conformance::judge(plan, key, ref::Format::fp32, in[i], d));
    i = (i + 1) % in.size();
  }
  state.counters["vectors_per_s"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}

// The model and the judge per vector, on the same vectors in the same run. The device value
// is the model's rounded to the format (the judgement's usual, one-interval path: it passes).
void ModelVsJudge(benchmark::State& state, std::string preset, Precision precision) {
  const ref::Format format = ref::formatOf(precision);
  const VariantKey key = resolvedFor(presetKey(preset), precision);
  const TermPlan plan = planFor(key);
  const conformance::JudgeSetup setup = conformance::judgeSetup(key, format, false);
  std::vector<vectors::BrdfInput> in = randomVectors();
  for (auto& v : in) v = conformance::roundInput(v, format);
  std::vector<float> device(3 * in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    const auto m = conformance::referenceValue(plan, key, in[i]);
    for (int c = 0; c < 3; ++c) device[3 * i + c] = static_cast<float>(ref::roundNearest(m[c], format));
  }
  std::vector<conformance::Judgement> judged(in.size());
  // the filter's caps: every vector may be decided by the filter, whatever its margin bound (what
  // check asks once a category's margin has reached 1)
  const std::vector<double> caps(in.size(), std::numeric_limits<double>::infinity());
  uint64_t certified = 0;
  double modelSeconds = 0, judgeSeconds = 0, batchSeconds = 0, batch4Seconds = 0, filterSeconds = 0, filter4Seconds = 0;
  const auto widths = conformance::judge_lanes::widthsForTest();
  size_t passed = 0;
  // run() on four lanes where the CPU has eight too (what an AVX2-only CPU runs): its thread CPU
  // seconds, 0 where there are no two widths; its verdicts counted as the others'
  auto onFourLanes = [&](auto&& run) {
    if (widths[1] != 4) return 0.0;
    const int saved = conformance::judge_lanes::useLanesForTest(4);
    const double t0 = threadCpuSeconds();
    run();
    const double seconds = threadCpuSeconds() - t0;
    conformance::judge_lanes::useLanesForTest(saved);
    for (const auto& j : judged) passed += j.verdict == conformance::Verdict::pass;
    return seconds;
  };
  for (auto _ : state) {
    const double t0 = threadCpuSeconds();
    for (const auto& v : in) benchmark::DoNotOptimize(conformance::referenceValue(plan, key, v));
    const double t1 = threadCpuSeconds();
    for (size_t i = 0; i < in.size(); ++i)
      passed += conformance::judge(setup, in[i], &device[3 * i]).verdict == conformance::Verdict::pass;
    const double t2 = threadCpuSeconds();
    // as check judges: judgeBatch, judge_lanes::lanes() vectors at a time (8 with AVX-512, 4 with AVX2)
    conformance::judgeBatch(setup, in, device.data(), 3, judged.data());
    const double t3 = threadCpuSeconds();
    for (const auto& j : judged) passed += j.verdict == conformance::Verdict::pass;
    // and, where the CPU has AVX-512, four at a time too (what an AVX2-only CPU runs)
    batch4Seconds += onFourLanes([&] { conformance::judgeBatch(setup, in, device.data(), 3, judged.data()); });
    // and as check judges most vectors: the filter first (judgeBatchFiltered), the full judge only
    // where it cannot decide; on both widths
    const double t6 = threadCpuSeconds();
    conformance::judgeBatchFiltered(setup, in, device.data(), 3, caps.data(), judged.data(), &certified);
    const double t7 = threadCpuSeconds();
    for (const auto& j : judged) passed += j.verdict == conformance::Verdict::pass;
    filter4Seconds +=
        onFourLanes([&] { conformance::judgeBatchFiltered(setup, in, device.data(), 3, caps.data(), judged.data()); });
    modelSeconds += t1 - t0;
    judgeSeconds += t2 - t1;
    batchSeconds += t3 - t2;
    filterSeconds += t7 - t6;
  }
  benchmark::DoNotOptimize(passed);
  const double n = double(in.size()) * double(state.iterations());
  state.counters["model_ns"] = modelSeconds / n * 1e9;
  state.counters["judge_ns"] = judgeSeconds / n * 1e9;
  state.counters["judge_over_model"] = judgeSeconds / modelSeconds;
  state.counters["batch_ns"] = batchSeconds / n * 1e9;
  state.counters["batch_over_model"] = batchSeconds / modelSeconds;
  state.counters["lanes"] = std::max(conformance::judge_lanes::lanes(), 1);
  state.counters["filtered_ns"] = filterSeconds / n * 1e9;
  state.counters["filtered_over_model"] = filterSeconds / modelSeconds;
  state.counters["filter_decided"] = double(certified) / n;
  if (widths[1] == 4 && conformance::judge_lanes::lanes() == 8) {
    state.counters["batch4_ns"] = batch4Seconds / n * 1e9;
    state.counters["batch4_over_model"] = batch4Seconds / modelSeconds;
    state.counters["filtered4_ns"] = filter4Seconds / n * 1e9;
    state.counters["filtered4_over_model"] = filter4Seconds / modelSeconds;
  }
}

// ---- vectors -----------------------------------------------------------------------------------

// kVectors of one category (an enumerated one's indices over and over) one at a time, as
// VectorStream made them before, and in batches into the same buffer, as it does now; for random
// also each compilation of its block the CPU runs. Single-threaded CPU time.
void VectorGeneration(benchmark::State& state, size_t category) {
  const vectors::Category& c = vectors::categories()[category];
  const size_t period = c.fixedCount && c.name != "workflow" ? c.fixedCount : kVectors;
  std::vector<vectors::BrdfInput> out(kVectors);
  const vectors::BlockCode codes[] = {vectors::BlockCode::avx512, vectors::BlockCode::avx2,
                                      vectors::BlockCode::baseline};
  double oneSeconds = 0, batchSeconds = 0, codeSeconds[3] = {0, 0, 0};
  const uint64_t seed = 1;
  for (auto _ : state) {
    const double t0 = threadCpuSeconds();
    for (size_t k = 0; k < kVectors; ++k) out[k] = c.make(seed, k % period);
    benchmark::DoNotOptimize(out.data());
    const double t1 = threadCpuSeconds();
    for (size_t at = 0; at < kVectors; at += period)
      vectors::fill(category, seed, 0, std::span(out).subspan(at, std::min(period, kVectors - at)));
    benchmark::DoNotOptimize(out.data());
    batchSeconds += threadCpuSeconds() - t1;
    oneSeconds += t1 - t0;
    if (c.name != "random") continue;
    for (int k = 0; k < 3; ++k) {
      if (!vectors::cpuRuns(codes[k])) continue;
      const double t2 = threadCpuSeconds();
      vectors::fillRandom(seed, 0, out, vectors::kRandomGuard, codes[k]);
      benchmark::DoNotOptimize(out.data());
      codeSeconds[k] += threadCpuSeconds() - t2;
    }
  }
  const double n = double(kVectors) * double(state.iterations());
  state.counters["one_at_a_time_ns"] = oneSeconds / n * 1e9;
  state.counters["batch_ns"] = batchSeconds / n * 1e9;
  state.counters["speedup"] = oneSeconds / batchSeconds;
  const char* names[] = {"avx512_ns", "avx2_ns", "baseline_ns"};
  for (int k = 0; k < 3; ++k)
    if (codeSeconds[k] > 0) state.counters[names[k]] = codeSeconds[k] / n * 1e9;
}

// ---- harness -----------------------------------------------------------------------------------

// The preset's check kernel (glsl fp32) on the device, or null after skipping the benchmark.
std::unique_ptr<backends::Program> checkProgram(benchmark::State& state, const std::string& preset) {
  std::string why;
  backends::Backend* backend = device(&why);
  if (!backend) {
    state.SkipWithError(("no Vulkan device: " + why).c_str());
    return nullptr;
  }
  const auto include = emitInclude(presetKey(preset), {Language::glsl, Precision::fp32, preset}).text;
  return backend->load(
      conformance::buildCheckKernel(include, Language::glsl, Precision::fp32, conformance::Api::vulkan, preset));
}

void harnessCounters(benchmark::State& state, double wall, double deviceNs) {
  const double n = double(state.iterations());
  state.counters["wall_ms"] = wall / n * 1e-6;
  state.counters["device_ms"] = deviceNs / n * 1e-6;
  state.counters["overhead_pct"] = 100 * (wall - deviceNs) / wall;
}

void Harness(benchmark::State& state, std::string preset) {
  auto program = checkProgram(state, preset);
  if (!program) return;
  const auto& in = randomVectors();
  std::vector<float> out(3 * kVectors);
  const std::span<const float> input(&in[0].n[0], kVectors * vectors::kInputFloats);
  program->run(input, out, kVectors);
  double wall = 0, deviceNs = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    deviceNs += program->run(input, out, kVectors);
    wall += std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
  }
  harnessCounters(state, wall, deviceNs);
}

// What `check` does since the zero-copy path: the vectors are written into the device's
// input memory (by the vector stream, here once before the loop: that is the workload's
// cost, not the harness's) and judged where the device wrote them; the harness is then
// submit, fence wait and the timestamp read.
void HarnessMapped(benchmark::State& state, std::string preset) {
  auto program = checkProgram(state, preset);
  if (!program) return;
  const auto& in = randomVectors();
  const std::span<float> mapped = program->mapInput(kVectors * vectors::kInputFloats);
  std::memcpy(mapped.data(), in.data(), mapped.size_bytes());
  double ns = 0;
  program->runMapped(kVectors, 3 * kVectors, ns);
  double wall = 0, deviceNs = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    benchmark::DoNotOptimize(program->runMapped(kVectors, 3 * kVectors, ns).data());
    wall += std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
    deviceNs += ns;
  }
  harnessCounters(state, wall, deviceNs);
}

}  // namespace
}  // namespace brdfgen::bench

int main(int argc, char** argv) {
  using namespace brdfgen::bench;
  for (const auto& p : brdfgen::presets()) {
    const std::string name(p.name);
    // Medians of 5 repetitions: the targets are stated for the median.
    benchmark::RegisterBenchmark(("generator/emit/" + name).c_str(), Emit, name)
        ->Unit(benchmark::kMillisecond)
        ->Repetitions(5)
        ->ReportAggregatesOnly(true);
    benchmark::RegisterBenchmark(("generator/emit+compile+validate/" + name).c_str(), EmitCompile, name, false)
        ->Unit(benchmark::kMillisecond)
        ->Repetitions(5)
        ->ReportAggregatesOnly(true);
    benchmark::RegisterBenchmark(("generator/emit+compile+validate+optimize/" + name).c_str(), EmitCompile, name, true)
        ->Unit(benchmark::kMillisecond)
        ->Repetitions(5)
        ->ReportAggregatesOnly(true);
  }
  for (const auto& p : brdfgen::presets()) {
    const std::string name(p.name);
    benchmark::RegisterBenchmark(("throughput/device-vs-native/" + name).c_str(), Throughput, name)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("throughput/device-timing-kernel/" + name).c_str(), TimingKernel, name)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  for (const auto& p : brdfgen::presets()) {
    const std::string name(p.name);
    benchmark::RegisterBenchmark(("reference/double/" + name).c_str(), ReferenceDouble, name);
    benchmark::RegisterBenchmark(("reference/interval-judge/" + name).c_str(), ReferenceInterval, name);
    for (brdfgen::Precision prec : {brdfgen::Precision::fp32, brdfgen::Precision::fp16})
      benchmark::RegisterBenchmark(("judge/model-vs-judge/" + name + "/" + std::string(brdfgen::name(prec))).c_str(),
                                   ModelVsJudge, name, prec)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(3)
          ->Repetitions(5)
          ->ReportAggregatesOnly(true);
    benchmark::RegisterBenchmark(("wgsl/pipeline-and-vector-cost/" + name).c_str(), WgslPaths, name)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(5);
    benchmark::RegisterBenchmark(("harness/run-wall-vs-device/" + name).c_str(), Harness, name)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("harness/mapped-wall-vs-device/" + name).c_str(), HarnessMapped, name)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  for (size_t c = 0; c < brdfgen::vectors::categories().size(); ++c)
    benchmark::RegisterBenchmark(
        ("vectors/one-at-a-time-vs-batch/" + std::string(brdfgen::vectors::categories()[c].name)).c_str(),
        VectorGeneration, c)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(5)
        ->Repetitions(5)
        ->ReportAggregatesOnly(true);
  registerSearchBenchmarks();
  registerCheckBenchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
