// The batch generator (conformance/vectors/batch.h, random_batch.h) against the one-at-a-time
// one (Category::make, the reference): the same vectors bit for bit, for every category, at
// several seeds and offsets, in every compilation of the block this CPU runs, and chunked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "conformance/vectors/batch.h"
#include "conformance/vectors/random_batch.h"
#include "conformance/vectors/vectors.h"

namespace brdfgen::vectors {
namespace {

constexpr uint64_t kSeeds[] = {1, 2, 0x9E3779B97F4A7C15ull};
// offsets: the start, one not a multiple of the block or of the 64 strata, and one near 2^64 (the
// index wraps as makeRandom's does)
constexpr uint64_t kFirsts[] = {0, (1ull << 40) + 1001, ~0ull - (1ull << 18)};
constexpr size_t kPerRun = 1 << 17;  // x 3 seeds x 3 offsets: over 10^6 vectors per category and code

const char* name(BlockCode code) {
  return code == BlockCode::avx512 ? "avx512" : code == BlockCode::avx2 ? "avx2" : "baseline";
}

// Where a batch first differs from make's vectors; -1 when it does not.
int64_t firstDifference(const Category& c, uint64_t seed, uint64_t first, const std::vector<BrdfInput>& batch) {
  for (size_t k = 0; k < batch.size(); ++k) {
    const BrdfInput want = c.make(seed, first + k);
    if (std::memcmp(&want, &batch[k], sizeof want) != 0) return static_cast<int64_t>(k);
  }
  return -1;
}

// What it cannot see: a guard too small. sin and cos within 2^-52 of libm's move a float so rarely
// that with no guard at all 0 of 4 194 304 vectors differed; that the guard suffices is the
// derivation's (random_batch.cpp), and that its path is makeRandom's EveryLaneOnTheGuardsPathIsMakeRandom's.
TEST(VectorBatches, RandomIsMakeRandomBitForBitInEveryBlockCode) {
  const Category& c = findCategory("random");
  const BlockCode codes[] = {BlockCode::avx512, BlockCode::avx2, BlockCode::baseline};
  for (BlockCode code : codes)
    if (!cpuRuns(code)) std::printf("[  SKIPPED ] block code %s: this CPU does not run it\n", name(code));
  std::vector<BrdfInput> want(kPerRun), batch(kPerRun);
  size_t slow[3] = {0, 0, 0}, total = 0;
  for (uint64_t seed : kSeeds)
    for (uint64_t first : kFirsts) {
      for (size_t k = 0; k < want.size(); ++k) want[k] = c.make(seed, first + k);
      total += want.size();
      for (int k = 0; k < 3; ++k) {
        if (!cpuRuns(codes[k])) continue;
        slow[k] += fillRandom(seed, first, batch, kRandomGuard, codes[k]);
        size_t at = 0;
        while (at < want.size() && std::memcmp(&want[at], &batch[at], sizeof(BrdfInput)) == 0) ++at;
        EXPECT_EQ(at, want.size()) << name(codes[k]) << " seed " << seed << " index " << first + at;
      }
    }
  EXPECT_GE(total, 1000000u);
  // the fast path is what was compared: the guard sends under 1% to makeRandom
  for (int k = 0; k < 3; ++k) EXPECT_LT(slow[k], total / 100) << name(codes[k]);
}

TEST(VectorBatches, WorkflowAndEveryCategoryAreMakesBitForBit) {
  const auto& list = categories();
  for (size_t i = 0; i < list.size(); ++i) {
    const Category& c = list[i];
    for (uint64_t seed : kSeeds) {
      if (c.fixedCount && c.name != "workflow") {  // an enumerated category: its own indices, in two batches
        std::vector<BrdfInput> head(c.fixedCount / 3), tail(c.fixedCount - c.fixedCount / 3);
        fill(i, seed, 0, head);
        fill(i, seed, head.size(), tail);
        EXPECT_EQ(firstDifference(c, seed, 0, head), -1) << c.name << " seed " << seed;
        EXPECT_EQ(firstDifference(c, seed, head.size(), tail), -1) << c.name << " seed " << seed;
        continue;
      }
      std::vector<BrdfInput> batch(3 * kPerRun);  // x 3 seeds: over 10^6 (workflow's index runs past 4096)
      fill(i, seed, kFirsts[1], batch);
      EXPECT_EQ(firstDifference(c, seed, kFirsts[1], batch), -1) << c.name << " seed " << seed;
    }
  }
}

TEST(VectorBatches, ChunksOfAnySizeGiveTheWholeBatch) {
  const size_t random = categoryIndex("random");
  std::vector<BrdfInput> whole(5000), chunked(whole.size());
  fill(random, 7, 123, whole);
  const size_t sizes[] = {1, 31, 32, 33, 64, 1000, 3};
  for (size_t at = 0, k = 0; at < chunked.size(); at += sizes[k++ % 7])
    fill(random, 7, 123 + at, std::span(chunked).subspan(at, std::min(sizes[k % 7], chunked.size() - at)));
  EXPECT_EQ(std::memcmp(whole.data(), chunked.data(), whole.size() * sizeof(BrdfInput)), 0);
}

TEST(VectorBatches, StreamInCheckChunksIsMakesVectors) {
  Selection sel = defaultSelection();
  sel.randomCount = 200000;
  sel.seed = 99;
  VectorStream stream(sel);
  std::vector<BrdfInput> buf(65536);  // conformance::CheckRequest's chunk
  std::vector<uint8_t> tags(buf.size());
  std::vector<uint64_t> seen(categories().size(), 0);
  uint64_t total = 0;
  while (size_t n = stream.next(buf, tags))
    for (size_t k = 0; k < n; ++k, ++total) {
      const BrdfInput want = categories()[tags[k]].make(sel.seed, seen[tags[k]]++);
      ASSERT_EQ(std::memcmp(&want, &buf[k], sizeof want), 0) << categories()[tags[k]].name << " " << seen[tags[k]] - 1;
    }
  EXPECT_EQ(total, stream.total());
}

TEST(VectorBatches, EveryLaneOnTheGuardsPathIsMakeRandom) {
  // a guard of 1 holds for no component: every vector of every block is makeRandom's own
  std::vector<BrdfInput> batch(4099);
  EXPECT_EQ(fillRandom(3, 17, batch, 1.0), batch.size());
  EXPECT_EQ(firstDifference(findCategory("random"), 3, 17, batch), -1);
}

TEST(VectorBatches, SinCosWithinTheGuardsBounds) {
  // the guard's derivation (random_batch.cpp) takes sinCosTurn within 2^-52 of the exact values
  // and libm's within K 2^-52 for K below 450; measured here, with long double as the exact values,
  // over [0, 2 pi) and at the quadrant boundaries the reduction switches at
  std::vector<double> x;
  for (int k = 0; k < 1 << 18; ++k) x.push_back(2 * M_PI * (k + 0.5) / (1 << 18));
  for (int q = 1; q <= 7; q += 2) {  // x 2 / pi rounds to another quadrant at odd multiples of pi / 4
    double below = q * M_PI / 4, above = below;
    for (int k = 0; k < 100; ++k)
      x.push_back(below = std::nextafter(below, 0.0)), x.push_back(above = std::nextafter(above, 7.0));
  }
  x.push_back(0.0);
  x.push_back(std::nextafter(2 * M_PI, 0.0));
  std::vector<double> s(x.size()), c(x.size());
  sinCosTurn(x.data(), s.data(), c.data(), x.size());
  long double ours = 0, libm = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    const long double S = std::sin(static_cast<long double>(x[k])), C = std::cos(static_cast<long double>(x[k]));
    ours = std::fmax(ours, std::fmax(std::fabs(s[k] - S), std::fabs(c[k] - C)));
    libm = std::fmax(libm, std::fmax(std::fabs(std::sin(x[k]) - S), std::fabs(std::cos(x[k]) - C)));
  }
  EXPECT_LE(ours, 0x1p-52L);
  EXPECT_LE(libm, 0x1p-52L);
}

}  // namespace
}  // namespace brdfgen::vectors
