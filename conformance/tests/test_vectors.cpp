// The vector categories (conformance/vectors/): each is reproducible, tagged, and has
// the property its description promises, measured in exact arithmetic on the stored
// floats (long double suffices at these magnitudes).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>
#include <sstream>
#include <string>

#include "conformance/judge/verdict.h"
#include "conformance/tests/cli_runner.h"
#include "conformance/vectors/vectors.h"
#include "model/format.h"

namespace brdfgen::vectors {
namespace {

using LD = long double;

LD dotl(const float* a, const float* b) { return LD(a[0]) * b[0] + LD(a[1]) * b[1] + LD(a[2]) * b[2]; }
LD lengthl(const float* a) { return std::sqrt(dotl(a, a)); }
// n . normalize(v + l), exactly on the stored floats
LD ndoth(const BrdfInput& in) {
  const LD s[3] = {LD(in.v[0]) + in.l[0], LD(in.v[1]) + in.l[1], LD(in.v[2]) + in.l[2]};
  const LD len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  return (in.n[0] * s[0] + in.n[1] * s[1] + in.n[2] * s[2]) / len;
}
LD vdoth(const BrdfInput& in) {
  const LD s[3] = {LD(in.v[0]) + in.l[0], LD(in.v[1]) + in.l[1], LD(in.v[2]) + in.l[2]};
  const LD len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  return (in.v[0] * s[0] + in.v[1] * s[1] + in.v[2] * s[2]) / len;
}
bool same(const BrdfInput& a, const BrdfInput& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool subnormal(float x) { return std::fpclassify(x) == FP_SUBNORMAL; }

template <class Fn>
void forEach(std::string_view category, Fn fn, std::initializer_list<uint64_t> seeds = {1, 2, 12345}) {
  const Category& c = findCategory(category);
  ASSERT_GT(c.fixedCount, 0u) << category;
  for (uint64_t seed : seeds)
    for (uint64_t i = 0; i < c.fixedCount; ++i) fn(c.make(seed, i), i);
}

const char* const kExpected[] = {"random",  "roughness-zero", "alpha2-underflow", "cancellation",
                                 "grazing", "backfacing",     "opposite",         "mirror",
                                 "retro",   "fresnel-edges",  "subnormal",        "huge"};

TEST(VectorCategories, RegistryListsEveryCategoryOnce) {
  std::set<std::string> names;
  for (const auto& c : categories()) {
    EXPECT_TRUE(names.insert(std::string(c.name)).second) << c.name;
    EXPECT_GT(c.description.size(), 30u) << c.name << ": say what it stresses";
    EXPECT_EQ(c.fixedCount == 0, c.name == "random") << c.name;
    EXPECT_EQ(&findCategory(c.name), &c);
  }
  for (const char* n : kExpected) EXPECT_TRUE(names.count(n)) << n;
  EXPECT_LT(categories().size(), 256u);  // the stream tags vectors with a uint8_t
  EXPECT_EQ(defaultSelection().categories.size(), categories().size());
}

TEST(VectorCategories, ReproducibleAndSeeded) {
  for (const auto& c : categories()) {
    const uint64_t n = c.fixedCount ? c.fixedCount : 64;
    bool seedMatters = false;
    for (uint64_t i = 0; i < n; ++i) {
      const BrdfInput a = c.make(1, i), b = c.make(1, i), other = c.make(2, i);
      ASSERT_TRUE(same(a, b)) << c.name << "[" << i << "] differs between two calls";
      seedMatters = seedMatters || !same(a, other);
      // fp32 inputs are finite (huge stops at FLT_MAX), whatever fp16 makes of them
      for (uint32_t k = 0; k < kInputFloats; ++k) ASSERT_TRUE(std::isfinite((&a.n[0])[k])) << c.name << "[" << i << "]";
    }
    EXPECT_TRUE(seedMatters) << c.name << ": the seed changes nothing";
  }
}

TEST(VectorCategories, StreamTagsEachVectorWithItsCategory) {
  Selection sel = defaultSelection();
  sel.randomCount = 100;
  VectorStream stream(sel);
  uint64_t expectTotal = 0;
  for (const auto& c : categories()) expectTotal += c.fixedCount ? c.fixedCount : 100;
  EXPECT_EQ(stream.total(), expectTotal);
  std::vector<BrdfInput> buf(37);
  std::vector<uint8_t> tags(37);
  std::vector<uint64_t> seen(categories().size(), 0);
  while (size_t n = stream.next(buf, tags))
    for (size_t i = 0; i < n; ++i) {
      ASSERT_LT(tags[i], categories().size());
      const Category& c = categories()[tags[i]];
      ASSERT_TRUE(same(buf[i], c.make(sel.seed, seen[tags[i]]))) << c.name;
      ++seen[tags[i]];
    }
  for (size_t c = 0; c < categories().size(); ++c)
    EXPECT_EQ(seen[c], categories()[c].fixedCount ? categories()[c].fixedCount : 100u) << categories()[c].name;
}

TEST(VectorCategories, RoughnessZeroHitsNdotHAsCloselyAsFloatAllows) {
  const std::set<float> rs = {0.0f, 1e-4f, 0.045f, 0.0469f, 0.089f};
  const double targets[] = {1.0, 1.0 - 0x1p-11, 1.0 - 0x1p-24};
  std::set<std::pair<float, double>> combos;
  forEach("roughness-zero", [&](const BrdfInput& in, uint64_t i) {
    ASSERT_TRUE(rs.count(in.roughness)) << i;
    const LD nh = ndoth(in);
    int hit = -1;
    for (int t = 0; t < 3; ++t)
      if (std::fabs(nh - targets[t]) <= (t == 0 ? 0.0L : 1e-3L * (1 - targets[t]))) hit = t;
    ASSERT_GE(hit, 0) << "roughness-zero[" << i << "]: n.h = " << static_cast<double>(nh);
    combos.insert({in.roughness, targets[hit]});
    EXPECT_NEAR(static_cast<double>(lengthl(in.n)), 1.0, 0x1p-22);
  });
  EXPECT_EQ(combos.size(), 15u);  // every r x n.h
}

TEST(VectorCategories, Alpha2UnderflowHasR4BelowFp16Normal) {
  int atPeak = 0;
  forEach("alpha2-underflow", [&](const BrdfInput& in, uint64_t i) {
    const double r = in.roughness, h = ref::roundNearest(r, ref::Format::fp16);
    EXPECT_LT(r * r * r * r, 0x1p-14) << i;
    EXPECT_LT(h * h * h * h, 0x1p-14) << i << ": after rounding to fp16";
    EXPECT_GT(ndoth(in), 0.899L);
    atPeak += ndoth(in) == 1.0L;
  });
  EXPECT_GT(atPeak, 0);
}

TEST(VectorCategories, CancellationHasNdotHWithinUlpsOfOne) {
  forEach("cancellation", [&](const BrdfInput& in, uint64_t i) {
    const LD gap = 1 - ndoth(in);
    EXPECT_GT(gap, 0.9L * 0x1p-24) << i;
    EXPECT_LT(gap, 1.01L * 3 * 0x1p-11) << i;
    // n.h^2 (in float) keeps at most a dozen of the digits 1 - n.h^2 needs
    EXPECT_GT(in.roughness, 0.0f);
  });
}

TEST(VectorCategories, GrazingDotsAreExact) {
  const std::set<double> grazing = {0.0, static_cast<double>(1e-7f), static_cast<double>(1e-4f),
                                    static_cast<double>(1e-2f)};
  int bothZero = 0;
  forEach("grazing", [&](const BrdfInput& in, uint64_t i) {
    const double nv = static_cast<double>(dotl(in.n, in.v)), nl = static_cast<double>(dotl(in.n, in.l));
    EXPECT_TRUE(grazing.count(nv) || grazing.count(nl)) << i << ": n.v " << nv << " n.l " << nl;
    bothZero += nv == 0 && nl == 0;
    const LD sum = std::sqrt(std::pow(LD(in.v[0]) + in.l[0], 2) + std::pow(LD(in.v[1]) + in.l[1], 2) +
                             std::pow(LD(in.v[2]) + in.l[2], 2));
    EXPECT_GT(sum, 0.5L) << i << ": never (nearly) opposite; that is `opposite`";
  });
  EXPECT_EQ(bothZero, 3 * 3);  // three roughnesses, three seeds
}

TEST(VectorCategories, BackfacingIsBelowTheHorizonAndUnnormalizedAboveOne) {
  forEach("backfacing", [&](const BrdfInput& in, uint64_t i) {
    const LD nv = dotl(in.n, in.v), nl = dotl(in.n, in.l);
    EXPECT_TRUE(nv < 0 || nl < 0) << i;
    EXPECT_LT(std::fabs(lengthl(in.v) - 1), 1e-6L) << i;
    EXPECT_LT(std::fabs(lengthl(in.l) - 1), 1e-6L) << i;
  });
  forEach("unnormalized", [&](const BrdfInput& in, uint64_t i) {
    const LD nv = dotl(in.n, in.v), nl = dotl(in.n, in.l);
    EXPECT_TRUE(std::fabs(nv) > 1 || std::fabs(nl) > 1 || lengthl(in.n) > 1 + 1e-9L) << i;
  });
}

TEST(VectorCategories, OppositeRetroMirror) {
  int exact = 0;
  forEach("opposite", [&](const BrdfInput& in, uint64_t i) {
    const LD s = std::sqrt(std::pow(LD(in.v[0]) + in.l[0], 2) + std::pow(LD(in.v[1]) + in.l[1], 2) +
                           std::pow(LD(in.v[2]) + in.l[2], 2));
    EXPECT_LT(s, 0.11L) << i;
    exact += s == 0;
  });
  EXPECT_EQ(exact, 10 * 3);
  forEach("retro", [&](const BrdfInput& in, uint64_t i) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(in.l[c], in.v[c]) << i;
  });
  forEach("mirror", [&](const BrdfInput& in, uint64_t i) {
    const LD nv = dotl(in.n, in.v);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(static_cast<double>(2 * nv * in.n[c] - in.v[c]), in.l[c], 1e-6) << i;
    EXPECT_NEAR(static_cast<double>(ndoth(in)), 1.0, 1e-7) << i;
  });
}

TEST(VectorCategories, FresnelEdges) {
  int low = 0, high = 0;
  forEach("fresnel-edges", [&](const BrdfInput& in, uint64_t i) {
    for (float f : in.f0) EXPECT_TRUE(f == 0.0f || f == 0.5f || f == 1.0f) << i;
    const LD vh = vdoth(in);
    low += vh <= 0.11L;
    high += vh >= 1 - 1e-6L;
    EXPECT_TRUE(vh <= 0.11L || vh >= 1 - 1e-6L || std::fabs(vh - 0.5L) < 1e-6L) << i << ": v.h " << double(vh);
  });
  EXPECT_GT(low, 0);
  EXPECT_GT(high, 0);
}

TEST(VectorCategories, SubnormalAndHugeInputs) {
  forEach("subnormal", [&](const BrdfInput& in, uint64_t i) {
    bool any = false;
    for (uint32_t k = 0; k < kInputFloats; ++k) any = any || subnormal((&in.n[0])[k]);
    EXPECT_TRUE(any) << "subnormal[" << i << "] has no subnormal input";
    // fp16 runs: the host flushes them to zero (they are far below 2^-24)
    const BrdfInput h = conformance::roundInput(in, ref::Format::fp16);
    for (uint32_t k = 0; k < kInputFloats; ++k)
      if (subnormal((&in.n[0])[k])) {
        EXPECT_EQ((&h.n[0])[k], 0.0f);
      }
  });
  int toInf = 0;
  forEach("huge", [&](const BrdfInput& in, uint64_t i) {
    float mx = 0;
    for (int c = 0; c < 3; ++c) mx = std::max({mx, in.albedo[c], in.f0[c]});
    EXPECT_GE(mx, 1e4f) << i;
    const BrdfInput h = conformance::roundInput(in, ref::Format::fp16);
    toInf += std::isinf(h.albedo[0]);
  });
  EXPECT_GT(toInf, 0);  // 65520 and above overflow in fp16 runs, on the host
}

TEST(VectorCategories, CsvIsExactHexFloat) {
  const Category& c = findCategory("subnormal");
  const BrdfInput in = c.make(1, 3);
  const std::string row = toCsvRow(c.name, 3, in);
  std::stringstream ss(row);
  std::string field;
  std::getline(ss, field, ',');
  EXPECT_EQ(field, "subnormal");
  std::getline(ss, field, ',');
  EXPECT_EQ(field, "3");
  for (uint32_t k = 0; k < kInputFloats; ++k) {
    ASSERT_TRUE(std::getline(ss, field, ','));
    EXPECT_EQ(std::strtof(field.c_str(), nullptr), (&in.n[0])[k]) << field;
  }
}

TEST(VectorsCli, ListsAndDumpsEveryCategory) {
  const auto list = testing::runCli("vectors --list");
  ASSERT_EQ(list.status, 0) << list.err;
  for (const auto& c : categories()) EXPECT_NE(list.out.find(std::string(c.name)), std::string::npos) << c.name;
  const auto dump = testing::runCli("vectors --category grazing");
  ASSERT_EQ(dump.status, 0) << dump.err;
  EXPECT_EQ(testing::lineCount(dump.out), static_cast<int>(findCategory("grazing").fixedCount) + 1);
}

}  // namespace
}  // namespace brdfgen::vectors
