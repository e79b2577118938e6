// The compile matrix: every preset, every axis value (in a valid key) and the
// pairwise covering set, each in GLSL and HLSL at fp32 and fp16, emitted, compiled with
// glslang and validated with SPIRV-Tools inside the check kernel, in parallel.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <thread>

#include "conformance/check/compile_matrix.h"
#include "conformance/tests/cli_runner.h"
#include "gen/pairwise.h"
#include "model/presets.h"

namespace brdfgen::conformance {
namespace {

std::vector<VariantKey> matrixKeys() {
  std::vector<VariantKey> keys = presetAndValueKeys();
  for (const auto& k : pairwiseKeys().keys)
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  return keys;
}

TEST(CompileMatrix, PresetsValuesAndPairwiseSetCompileInEveryTarget) {
  const auto keys = matrixKeys();
  const auto targets = allTargets();
  const CompileSummary s = compileKeys(keys, targets);
  for (const auto& f : s.failures)
    ADD_FAILURE() << name(f.target.lang) << " " << name(f.target.precision) << " " << f.key.str() << ": " << f.message;
  std::printf("compile matrix: %zu shaders (%zu keys x %zu targets) on %u threads in %.2f s, %zu failed\n", s.shaders,
              keys.size(), targets.size(), s.threads, s.seconds, s.failures.size());
  RecordProperty("shaders", static_cast<int>(s.shaders));
  RecordProperty("keys", static_cast<int>(keys.size()));
  RecordProperty("threads", static_cast<int>(s.threads));
  RecordProperty("seconds", std::to_string(s.seconds));
  RecordProperty("failures", static_cast<int>(s.failures.size()));
  EXPECT_EQ(s.shaders, keys.size() * targets.size());
}

// glslang promises thread safety per TShader once InitializeProcess ran; hold it to that:
// compiles racing on more threads than cores give the same SPIR-V, word for word, as one
// thread compiling alone.
TEST(CompileMatrix, ParallelCompilesGiveTheSameSpirvAsSerial) {
  std::vector<VariantKey> keys;
  for (const auto& p : presets()) keys.push_back(presetKey(p.name));
  for (const auto& k : pairwiseKeys().keys)
    if (keys.size() < 8 && std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  const auto targets = allTargets();
  const size_t jobs = keys.size() * targets.size();
  auto compileJob = [&](size_t i) {
    try {
      return compileVariant(keys[i / targets.size()], targets[i % targets.size()]);
    } catch (const std::exception&) {
      return std::vector<uint32_t>{};  // a failing key fails the matrix test; here: same result
    }
  };
  std::vector<std::vector<uint32_t>> serial(jobs);
  for (size_t i = 0; i < jobs; ++i) serial[i] = compileJob(i);
  constexpr unsigned kThreads = 8;
  constexpr size_t kRounds = 3;
  std::vector<std::vector<uint32_t>> parallel(jobs * kRounds);
  std::atomic<size_t> next{0};
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < kThreads; ++t)
    pool.emplace_back([&] {
      for (size_t i; (i = next.fetch_add(1)) < parallel.size();) parallel[i] = compileJob(i % jobs);
    });
  for (auto& t : pool) t.join();
  for (size_t i = 0; i < parallel.size(); ++i)
    EXPECT_EQ(parallel[i], serial[i % jobs])
        << keys[(i % jobs) / targets.size()].str() << " target " << (i % jobs) % targets.size();
}

TEST(CompileCli, AllValuesInOneTarget) {
  const auto r = testing::runCli("compile --all-values --lang glsl --precision fp32 -j 2");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("compiled "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" 0 failed"), std::string::npos) << r.out;
}

TEST(CompileCli, LimitProjectsTheFullSpace) {
  const auto r = testing::runCli("compile --limit 2 --seed 7 --lang hlsl --precision fp16");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("projected for the whole key space"), std::string::npos) << r.out;
  EXPECT_EQ(testing::runCli("compile --full --pairwise").status, 2);
  EXPECT_EQ(testing::runCli("compile --seed 3").status, 2);
  EXPECT_EQ(testing::runCli("compile --lang msl").status, 2);
}

}  // namespace
}  // namespace brdfgen::conformance
