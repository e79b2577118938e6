#include "conformance/bench/search_bench.h"

#include <benchmark/benchmark.h>
#include <time.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "conformance/backends/select.h"
#include "conformance/check/identify.h"
#include "conformance/parallel.h"
#include "conformance/tests/oracle/pairwise_scan.h"  // the pairwise cover before bit sets
#include "gen/pairwise.h"
#include "model/error.h"
#include "model/variant_key.h"

namespace brdfgen::bench {
namespace {

using conformance::threadCpuSeconds;
using Clock = std::chrono::steady_clock;

// ---- pairwise and identify ---------------------------------------------------------------------

// The process's CPU time in seconds (identify judges on every core).
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// The cover of the table's valid keys (what pairwiseKeys() builds once per process): the
// scanning cover it replaced (conformance/tests/oracle/pairwise_scan.h) and coverPairs on the
// same rows, single-threaded CPU time, with the enumeration of the rows both start from.
void PairwiseCover(benchmark::State& state) {
  std::vector<size_t> sizes;
  for (const auto& a : axes()) sizes.push_back(axisValues(a.axis).size());
  double enumerate = 0, scan = 0, sets = 0;
  size_t keys = 0, rowCount = 0;
  for (auto _ : state) {
    const double t0 = threadCpuSeconds();
    std::vector<ValueCode> rows;
    forEachValidCode([&](const ValueIndices& code) { rows.push_back(code); });
    const double t1 = threadCpuSeconds();
    const PairCover before = oracle::coverPairsByScan(rows, sizes);
    const double t2 = threadCpuSeconds();
    const PairCover after = coverPairs(rows, sizes);
    const double t3 = threadCpuSeconds();
    if (after.rows != before.rows) state.SkipWithError("coverPairs differs from the scanning cover");
    enumerate += t1 - t0;
    scan += t2 - t1;
    sets += t3 - t2;
    keys = after.rows.size();
    rowCount = rows.size();
  }
  const double n = double(state.iterations());
  state.counters["rows"] = double(rowCount);
  state.counters["keys"] = double(keys);
  state.counters["enumerate_s"] = enumerate / n;
  state.counters["scan_s"] = scan / n;
  state.counters["bitsets_s"] = sets / n;
  state.counters["scan_over_bitsets"] = scan / sets;
}

struct IdentifyCase {
  std::string name, file;  // file: under BRDFGEN_SOURCE_DIR
  Language lang = Language::glsl;
  Precision precision = Precision::fp32;
};

// identify's defaults (4000 random vectors and the stiff ones) on one include, stopping keys
// early (what identify does) and judging every examined key on the whole subset (what it did),
// in one run on the same device: wall and process CPU time, the vectors the search judged. Both
// must give the same report (SkipWithError otherwise).
void IdentifySearch(benchmark::State& state, IdentifyCase c) {
  std::string why;
  backends::Backend* backend = device(&why);
  if (!backend) {
    state.SkipWithError(("no Vulkan device: " + why).c_str());
    return;
  }
  std::ifstream file(std::string(BRDFGEN_SOURCE_DIR) + "/" + c.file);
  std::stringstream text;
  text << file.rdbuf();
  conformance::IdentifyRequest req;
  req.includeText = text.str();
  req.lang = c.lang;
  req.precision = c.precision;
  req.selection.randomCount = 4000;
  double wall[2] = {0, 0}, cpu[2] = {0, 0};
  uint64_t judged[2] = {0, 0};
  size_t keys = 0;
  for (auto _ : state) {
    std::string report[2];
    for (int every = 0; every < 2; ++every) {
      req.stopEarly = every == 0;
      const auto t0 = Clock::now();
      const double c0 = processCpuSeconds();
      const auto r = conformance::identify(req, *backend);
      cpu[every] += processCpuSeconds() - c0;
      wall[every] += std::chrono::duration<double>(Clock::now() - t0).count();
      judged[every] += r.subsetJudgements;
      keys = r.keysExamined;
      report[every] = conformance::formatIdentify(r);
      report[every].erase(0, report[every].find('\n'));  // the first line has the timings
    }
    if (report[0] != report[1]) state.SkipWithError("the reports differ with and without the stops");
  }
  const double n = double(state.iterations());
  state.counters["keys"] = double(keys);
  state.counters["stopped_wall_s"] = wall[0] / n;
  state.counters["stopped_cpu_s"] = cpu[0] / n;
  state.counters["every_wall_s"] = wall[1] / n;
  state.counters["every_cpu_s"] = cpu[1] / n;
  state.counters["every_over_stopped_cpu"] = cpu[1] / cpu[0];
  state.counters["stopped_judged"] = double(judged[0]) / n;
  state.counters["every_judged"] = double(judged[1]) / n;
}

}  // namespace

void registerSearchBenchmarks() {
  benchmark::RegisterBenchmark("pairwise/cover/scan-vs-bitsets", PairwiseCover)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1)
      ->Repetitions(3)
      ->ReportAggregatesOnly(true);
  const IdentifyCase identifyCases[] = {
      {"filament", "golden/filament.glsl.fp32.glsl"},
      {"three", "conformance/tests/data/three.glsl"},
      {"godot", "conformance/tests/data/godot.glsl"},
      {"unity-urp", "conformance/tests/data/unity_urp.hlsl", Language::hlsl},
      {"bevy-wgsl", "conformance/tests/data/bevy.wgsl", Language::wgsl},
  };
  for (const auto& c : identifyCases)
    benchmark::RegisterBenchmark(("identify/stop-early-vs-every-vector/" + c.name).c_str(), IdentifySearch, c)
        ->Unit(benchmark::kSecond)
        ->UseRealTime()
        ->Iterations(1);
}

}  // namespace brdfgen::bench
