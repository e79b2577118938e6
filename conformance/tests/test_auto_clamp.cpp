// clamp=auto (model/auto_clamp.cpp) on its own: the derived minimum roughness r* is the
// bound its criterion defines, for every NDF x remap x precision: D stays finite (and nonzero
// at the peak) at r* and above, and fails just below it. No device: the criterion is the
// reference's own D evaluated with every operation rounded to nearest in the format.
// (VariantKeyAuto in test_variant_key.cpp covers resolving, printing and the emitted note.)
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "model/format.h"
#include "model/precision.h"
#include "model/presets.h"
#include "model/variant_key.h"

namespace brdfgen {
namespace {

VariantKey autoKey(const std::string& ndf, const std::string& remap) {
  VariantKey k = VariantKey::parse(std::string(findPreset("lecture").key));
  k[Axis::clamp] = {"auto", std::nullopt};
  k[Axis::ndf] = {ndf, std::nullopt};
  k[Axis::remap] = {remap, std::nullopt};
  requireValid(k);
  return k;
}

struct Case {
  std::string ndf, remap;
  Precision precision;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const std::string ndf : {"ggx", "ggx-lagrange", "beckmann", "blinn-phong"})
    for (const std::string remap : {"linear", "squared"})
      for (Precision p : {Precision::fp32, Precision::fp16}) out.push_back({ndf, remap, p});
  return out;
}

std::string label(const Case& c) { return "ndf=" + c.ndf + ",remap=" + c.remap + " " + std::string(name(c.precision)); }

TEST(AutoClamp, TheDerivedBoundIsTight) {
  int tight = 0;
  for (const Case& c : cases()) {
    const VariantKey k = autoKey(c.ndf, c.remap);
    const double r = *resolvedFor(k, c.precision)[Axis::clamp].param;
    const ref::Format f = ref::formatOf(c.precision);
    EXPECT_EQ(ref::roundNearest(r, f), r) << label(c);
    if (r >= 1.0) {  // no roughness works: r = 1 is the clamp, and it fails too
      EXPECT_FALSE(autoClampHolds(k, c.precision, 1.0)) << label(c);
      continue;
    }
    EXPECT_TRUE(autoClampHolds(k, c.precision, r)) << label(c) << " r* = " << r;
    const double below = ref::roundDown(std::nextafter(r, 0.0), f);
    if (below >= ref::traits(f).minNormal()) {
      EXPECT_FALSE(autoClampHolds(k, c.precision, below))
          << label(c) << ": r* = " << r << " is not the smallest, " << below << " holds too";
      ++tight;
    }
  }
  EXPECT_GE(tight, 12) << "most cases have a format value just below r* to fail";
}

TEST(AutoClamp, HoldsEverywhereAboveTheBound) {
  for (const Case& c : cases()) {
    const VariantKey k = autoKey(c.ndf, c.remap);
    const double r = *resolvedFor(k, c.precision)[Axis::clamp].param;
    if (r >= 1.0) continue;
    const ref::Format f = ref::formatOf(c.precision);
    // 40 log-spaced format values in (r*, 1], different from the 256 the derivation checks.
    for (int i = 1; i <= 40; ++i) {
      const double y = ref::roundNearest(r * std::pow(1.0 / r, (i - 0.37) / 40.0), f);
      EXPECT_TRUE(autoClampHolds(k, c.precision, y)) << label(c) << ": fails at r = " << y << " above r* = " << r;
    }
  }
}

TEST(AutoClamp, TheBoundIsTheNdfsOwnWhateverTheDClamp) {
  for (Precision p : {Precision::fp32, Precision::fp16}) {
    VariantKey k = autoKey("ggx", "squared");
    const double r = *resolvedFor(k, p)[Axis::clamp].param;
    k[Axis::dclamp] = {"max", 65504.0};
    EXPECT_EQ(*resolvedFor(k, p)[Axis::clamp].param, r) << name(p);
    EXPECT_EQ(autoClampHolds(k, p, r), true);
  }
}

}  // namespace
}  // namespace brdfgen
