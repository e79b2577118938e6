// The claims table (conformance/judge/claims.h) against the model itself, over the
// whole key space, on the CPU: every key that claims reciprocity is reciprocal in double on
// random pairs, and every key that claims non-negativity is non-negative on random vectors.
// The device tests (test_properties_on_device.cpp) hold presets and the pairwise set to the
// same claims through the shader; this one checks the table is right for every axis value.
#include <gtest/gtest.h>

#include <cmath>

#include "conformance/judge/claims.h"
#include "conformance/properties/properties.h"
#include "conformance/vectors/vectors.h"
#include "model/brdf_direct.h"
#include "model/terms.h"

namespace brdfgen {
namespace {

ref::Inputs<double> unitInputs(const vectors::BrdfInput& in) {
  auto unit = [](const float* f) {
    const double x = f[0], y = f[1], z = f[2], len = std::sqrt(x * x + y * y + z * z);
    return ref::Vec3<double>(x / len, y / len, z / len);
  };
  ref::Inputs<double> r;
  r.n = unit(in.n);
  r.v = unit(in.v);
  r.l = unit(in.l);
  r.albedo = {in.albedo[0], in.albedo[1], in.albedo[2]};
  r.roughness = in.roughness;
  r.metalness = in.metalness;
  r.f0 = {in.f0[0], in.f0[1], in.f0[2]};
  return r;
}

TEST(ClaimsAgainstTheModel, EveryClaimedReciprocityAndNonNegativityHoldsAcrossTheKeySpace) {
  const size_t count = countValidKeys();
  const auto& random = vectors::findCategory("random");
  const size_t kStride = count / 1350 | 1;  // ~1350 keys, every axis value many times over
  size_t reciprocal = 0, notReciprocal = 0, checkedKeys = 0;
  for (size_t k = 0; k < count; k += kStride) {
    const VariantKey at = validKeyAt(k);
    const VariantKey key = resolvedFor(at, Precision::fp32);
    const TermPlan plan = planFor(key);
    const auto claims = conformance::claimsOf(at);
    ++checkedKeys;
    double asymmetry = 0;
    for (uint64_t i = 0; i < 64; ++i) {
      const auto in = unitInputs(random.make(k, i));
      const double nl = ref::dot(in.n, in.l), nv = ref::dot(in.n, in.v);
      const auto f = ref::brdf_direct(plan, key, in);
      // Non-negativity: no channel below zero. A NaN is not negative: the random endpoints
      // (roughness = 0 exactly) reach the 0/0 of the unclamped NDFs, a model non-finite
      // finding that check reports on its own (model-nan), not a broken claim.
      if (claims.nonNegative.claimed) {
        ASSERT_FALSE(f.x < 0 || f.y < 0 || f.z < 0) << key.str() << " vector " << i;
      }
      if (nl < 1e-3 || nv < 1e-3) continue;
      auto swapped = in;
      std::swap(swapped.v, swapped.l);
      const auto g = ref::brdf_direct(plan, key, swapped);
      for (const auto& [a, b] : {std::pair{f.x, g.x}, std::pair{f.y, g.y}, std::pair{f.z, g.z}}) {
        const double fa = a / nl, fb = b / nv, scale = std::fmax(std::fabs(fa), std::fabs(fb));
        if (scale > 1e-30) asymmetry = std::fmax(asymmetry, std::fabs(fa - fb) / scale);
      }
    }
    if (claims.reciprocal.claimed) {
      ++reciprocal;
      EXPECT_LE(asymmetry, conformance::kModelReciprocity) << key.str() << ": " << claims.reciprocal.why;
    } else if (asymmetry > conformance::kModelReciprocity) {
      ++notReciprocal;
    }
  }
  EXPECT_GT(checkedKeys, 1000u);
  EXPECT_GT(reciprocal, 100u);
  // The unclaimed side must show up too, or the claim would be vacuous: max(n.v, n.l) and
  // abs-eps are visibly asymmetric on these pairs (clamp-min only below n.v = 1e-4).
  EXPECT_GT(notReciprocal, 100u);
}

}  // namespace
}  // namespace brdfgen
