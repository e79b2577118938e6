// The pairwise covering set (gen/pairwise.h): every pair of axis values that some valid key
// contains is in some generated key, checked against a brute-force enumeration of
// allValidKeys(); every key valid; the same set on every run, and the same rows in the same
// order as the frozen scanning cover (conformance/tests/oracle/pairwise_scan.h). The algorithm
// is also run on synthetic spaces, with constraints that forbid pairs only through a third axis.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <set>

#include "conformance/tests/oracle/pairwise_scan.h"  // the cover before bit sets, brdfgen::oracle
#include "gen/pairwise.h"
#include "model/presets.h"

namespace brdfgen {
namespace {

using Pair = std::pair<std::pair<size_t, size_t>, std::pair<size_t, size_t>>;  // (axis, value index) x 2

std::array<size_t, kAxisCount> indicesOf(const VariantKey& k) {
  std::array<size_t, kAxisCount> out{};
  for (size_t c = 0; c < kAxisCount; ++c) {
    const auto& list = axisValues(axes()[c].axis);
    out[c] = std::find(list.begin(), list.end(), k[axes()[c].axis].value) - list.begin();
  }
  return out;
}

// Flags in a table over (axis, value) x (axis, value), then the distinct pairs as a set
// (a std::set per key and pair is too slow for 100 000+ keys).
// `each` visits the keys' value indices.
std::set<Pair> pairsOfIndices(const std::function<void(const std::function<void(const ValueIndices&)>&)>& each) {
  std::array<size_t, kAxisCount + 1> offset{};
  for (size_t c = 0; c < kAxisCount; ++c) offset[c + 1] = offset[c] + axisValues(axes()[c].axis).size();
  const size_t values = offset[kAxisCount];
  std::vector<uint8_t> seen(values * values, 0);
  each([&](const ValueIndices& idx) {
    for (size_t i = 0; i < kAxisCount; ++i)
      for (size_t j = i + 1; j < kAxisCount; ++j) seen[(offset[i] + idx[i]) * values + offset[j] + idx[j]] = 1;
  });
  std::set<Pair> out;
  for (size_t i = 0; i < kAxisCount; ++i)
    for (size_t j = i + 1; j < kAxisCount; ++j)
      for (size_t a = 0; a < offset[i + 1] - offset[i]; ++a)
        for (size_t b = 0; b < offset[j + 1] - offset[j]; ++b)
          if (seen[(offset[i] + a) * values + offset[j] + b]) out.insert({{i, a}, {j, b}});
  return out;
}

std::set<Pair> pairsOf(const std::vector<VariantKey>& keys) {
  return pairsOfIndices([&](const std::function<void(const ValueIndices&)>& visit) {
    for (const auto& k : keys) {
      const auto idx = indicesOf(k);
      ValueIndices code{};
      for (size_t c = 0; c < kAxisCount; ++c) code[c] = static_cast<uint8_t>(idx[c]);
      visit(code);
    }
  });
}

std::string describe(const Pair& p) {
  return std::string(axes()[p.first.first].name) + "=" + axisValues(axes()[p.first.first].axis)[p.first.second] +
         " with " + std::string(axes()[p.second.first].name) + "=" +
         axisValues(axes()[p.second.first].axis)[p.second.second];
}

double secondsOf(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(Pairwise, CoversEveryAllowedPairOfTheTable) {
  PairwiseSet set;
  const double seconds = secondsOf([&] { set = pairwiseKeys(); });
  const std::set<Pair> allowed = pairsOfIndices(forEachValidCode), covered = pairsOf(set.keys);
  const size_t validKeys = countValidKeys();
  for (const Pair& p : allowed) EXPECT_TRUE(covered.count(p)) << "not covered: " << describe(p);
  EXPECT_EQ(set.allowedPairs, allowed.size());
  EXPECT_EQ(set.validKeys, validKeys);
  std::printf("pairwise: %zu keys cover %zu allowed pairs of %zu valid keys (%.3f s)\n", set.keys.size(),
              allowed.size(), validKeys, seconds);
  RecordProperty("pairwise_keys", static_cast<int>(set.keys.size()));
  RecordProperty("allowed_pairs", static_cast<int>(allowed.size()));
  RecordProperty("valid_keys", static_cast<int>(validKeys));
  RecordProperty("seconds", std::to_string(seconds));
  // Generous for a shared 2-core machine; it takes a fraction of that.
  EXPECT_LT(seconds, 5.0);
}

TEST(Pairwise, EveryKeyIsValidDistinctAndReadsBack) {
  const auto keys = pairwiseKeys().keys;
  ASSERT_FALSE(keys.empty());
  for (size_t i = 0; i < keys.size(); ++i) {
    EXPECT_EQ(invalidReason(keys[i]), std::nullopt) << keys[i].str();
    EXPECT_EQ(VariantKey::parse(keys[i].str()), keys[i]) << "not at the default parameter: " << keys[i].str();
    for (size_t j = 0; j < i; ++j) EXPECT_NE(keys[i], keys[j]) << keys[i].str();
  }
}

TEST(Pairwise, IsDeterministic) {
  const auto a = pairwiseKeys().keys, b = pairwiseKeys().keys;
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].str(), b[i].str());
}

// The table's valid keys in allValidKeys() order, as coverPairs takes them.
std::vector<ValueCode> tableRows() {
  std::vector<ValueCode> rows;
  forEachValidCode([&](const ValueIndices& code) { rows.push_back(code); });
  return rows;
}

std::vector<size_t> tableSizes() {
  std::vector<size_t> sizes;
  for (const auto& a : axes()) sizes.push_back(axisValues(a.axis).size());
  return sizes;
}

TEST(Pairwise, TheTablesCoverIsTheScanningCovers) {
  const std::vector<ValueCode> rows = tableRows();
  const PairCover cover = coverPairs(rows, tableSizes()), scan = oracle::coverPairsByScan(rows, tableSizes());
  EXPECT_EQ(cover.rows, scan.rows);
  EXPECT_EQ(cover.allowedPairs, scan.allowedPairs);
  ASSERT_EQ(pairwiseKeys().keys.size(), scan.rows.size());
  for (size_t i = 0; i < scan.rows.size(); ++i) {
    std::array<size_t, kAxisCount> code{};
    for (size_t c = 0; c < kAxisCount; ++c) code[c] = rows[scan.rows[i]][c];
    EXPECT_EQ(indicesOf(pairwiseKeys().keys[i]), code) << "key " << i << ": " << pairwiseKeys().keys[i].str();
  }
}

TEST(Pairwise, ValueCoveringKeysHaveEveryUsableValue) {
  const VariantKey base = presetKey(presets().front().name);
  const auto keys = valueCoveringKeys(base);
  ASSERT_FALSE(keys.empty());
  EXPECT_EQ(keys.front(), base);
  std::set<std::pair<size_t, size_t>> usable, seen;
  std::array<std::array<bool, 256>, kAxisCount> used{};
  forEachValidCode([&](const ValueIndices& idx) {
    for (size_t c = 0; c < kAxisCount; ++c) used[c][idx[c]] = true;
  });
  for (size_t c = 0; c < kAxisCount; ++c)
    for (size_t v = 0; v < 256; ++v)
      if (used[c][v]) usable.insert({c, v});
  for (const auto& k : keys) {
    EXPECT_EQ(invalidReason(k), std::nullopt) << k.str();
    const auto idx = indicesOf(k);
    for (size_t c = 0; c < kAxisCount; ++c) seen.insert({c, idx[c]});
  }
  EXPECT_EQ(seen, usable);
  for (size_t i = 0; i < keys.size(); ++i)
    for (size_t j = 0; j < i; ++j) EXPECT_NE(keys[i], keys[j]);
  const auto both = presetAndValueKeys();
  for (const auto& p : presets()) EXPECT_NE(std::find(both.begin(), both.end(), presetKey(p.name)), both.end());
}

// --- the algorithm on synthetic spaces ---

struct Space {
  std::vector<size_t> sizes;
  std::vector<ValueCode> rows;
};

Space product(const std::vector<size_t>& sizes, const std::function<bool(const ValueCode&)>& allowed) {
  Space s{sizes, {}};
  ValueCode code{};
  for (;;) {
    if (allowed(code)) s.rows.push_back(code);
    size_t c = sizes.size();
    while (c-- > 0) {
      if (++code[c] < sizes[c]) break;
      code[c] = 0;
      if (c == 0) return s;
    }
  }
}

void expectCovers(const Space& s, const PairCover& cover) {
  using P = std::array<size_t, 4>;
  auto pairs = [&](const std::vector<size_t>& which) {
    std::set<P> out;
    for (size_t r : which)
      for (size_t i = 0; i < s.sizes.size(); ++i)
        for (size_t j = i + 1; j < s.sizes.size(); ++j) out.insert({i, s.rows[r][i], j, s.rows[r][j]});
    return out;
  };
  std::vector<size_t> all(s.rows.size());
  for (size_t r = 0; r < all.size(); ++r) all[r] = r;
  const auto allowed = pairs(all), covered = pairs(cover.rows);
  EXPECT_EQ(covered, allowed);
  EXPECT_EQ(cover.allowedPairs, allowed.size());
  for (size_t r : cover.rows) EXPECT_LT(r, s.rows.size());
}

TEST(Pairwise, ThreeBinaryColumnsTakeFourRows) {
  const Space s = product({2, 2, 2}, [](const ValueCode&) { return true; });
  const PairCover cover = coverPairs(s.rows, s.sizes);
  expectCovers(s, cover);
  EXPECT_EQ(cover.rows.size(), 4u);  // the optimum
}

TEST(Pairwise, ScalesToALargeConstrainedSpace) {
  // 10 axes of 2..7 values (725 760 tuples), constraints of the kinds terms.def has (one
  // value forces another, two values exclude each other) and one acting through a third
  // axis: 7=1 forces 8=0, and 8=0 excludes 0=3, so (7=1, 0=3) is never allowed.
  const Space s = product({7, 6, 5, 4, 4, 3, 3, 3, 2, 2}, [](const ValueCode& k) {
    if ((k[2] == 0) != (k[3] == 0)) return false;
    if (k[0] == 6 && k[1] == 5) return false;
    if (k[4] == 1 && k[5] == 2 && k[6] != 0) return false;
    if (k[7] == 1 && k[8] != 0) return false;
    if (k[8] == 0 && k[0] == 3) return false;
    return true;
  });
  PairCover cover;
  const double seconds = secondsOf([&] { cover = coverPairs(s.rows, s.sizes); });
  expectCovers(s, cover);
  for (size_t r : cover.rows) EXPECT_FALSE(s.rows[r][7] == 1 && s.rows[r][0] == 3);
  // At least 7 x 6 rows are needed (columns 0 and 1); greedy stays near that.
  EXPECT_GE(cover.rows.size(), 41u);
  EXPECT_LE(cover.rows.size(), 70u);
  std::printf("pairwise on %zu synthetic tuples: %zu rows for %zu pairs (%.3f s)\n", s.rows.size(), cover.rows.size(),
              cover.allowedPairs, seconds);
  RecordProperty("synthetic_rows", static_cast<int>(cover.rows.size()));
  RecordProperty("synthetic_seconds", std::to_string(seconds));
  EXPECT_LT(seconds, 5.0);
}

// Synthetic spaces of several shapes, their rows in odometer order and shuffled (the cover reads
// no order into them), with a column of one value and one of 64 values: the same
// rows in the same order as the scanning cover.
TEST(Pairwise, SyntheticCoversAreTheScanningCovers) {
  struct Shape {
    std::vector<size_t> sizes;
    std::function<bool(const ValueCode&)> allowed;
  };
  const Shape shapes[] = {
      {{2, 2, 2}, [](const ValueCode&) { return true; }},
      {{3}, [](const ValueCode&) { return true; }},
      {{5, 1, 4, 3}, [](const ValueCode& k) { return !(k[0] == 4 && k[3] == 2); }},
      {{7, 6, 5, 4, 4, 3, 3, 3, 2, 2},
       [](const ValueCode& k) {
         if ((k[2] == 0) != (k[3] == 0)) return false;
         if (k[0] == 6 && k[1] == 5) return false;
         if (k[7] == 1 && k[8] != 0) return false;
         return !(k[8] == 0 && k[0] == 3);
       }},
      {{64, 3, 2, 5}, [](const ValueCode& k) { return (k[0] + k[1] + k[3]) % 3 != 0 || k[2] == 1; }},
  };
  uint64_t state = 1;
  for (const Shape& shape : shapes) {
    Space s = product(shape.sizes, shape.allowed);
    for (int shuffled = 0; shuffled < 2; ++shuffled) {
      if (shuffled)
        for (size_t i = s.rows.size(); i > 1; --i) {
          state = state * 6364136223846793005ull + 1442695040888963407ull;
          std::swap(s.rows[i - 1], s.rows[(state >> 33) % i]);
        }
      const PairCover cover = coverPairs(s.rows, s.sizes), scan = oracle::coverPairsByScan(s.rows, s.sizes);
      EXPECT_EQ(cover.rows, scan.rows) << s.rows.size() << " rows" << (shuffled ? ", shuffled" : "");
      EXPECT_EQ(cover.allowedPairs, scan.allowedPairs);
      expectCovers(s, cover);
    }
  }
}

}  // namespace
}  // namespace brdfgen
