// Physical properties measured on the device, from the emitted include itself:
// non-negativity, reciprocity, D normalization, the weak white furnace and the directional
// albedo E(v) <= 1. Integrals are summed in double over device evaluations, and each one's
// tolerance is the sum of three parts computed alongside it (docs/properties.md):
//   quadrature      |Q_N - Q_{N/2}| of the model on exact inputs: the rule's own error
//   inputRounding   |Q(model at the inputs the device saw) - Q(model at exact inputs)|
//   implementation  sum of |weight| x max(hi - ref, ref - lo) over the nodes: how far the
//                   precision table (interval.h) lets a conforming device stray
// so "the model has the property" and "the shader computes the model" stay apart.
#pragma once
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/judge/claims.h"
#include "conformance/kernel/kernel.h"
#include "conformance/variant_under_test.h"
#include "model/syntax.h"
#include "model/variant_key.h"

namespace brdfgen::conformance {

// The variant under test, and how its properties are measured.
struct PropertyTarget : VariantUnderTest {
  Api api = Api::vulkan;
  std::string probeText;  // its term probe (term_probe.h); empty: emitted from the key
  // False for a user's own include: no term probe exists for it, so D normalization and
  // the weak furnace (which need D and G1 alone) are left out of measureProperties.
  bool hasProbe = true;
};

struct IntegralCheck {
  std::string property, at;
  double expected = 0;
  bool upperBound = false;  // `expected` bounds the integral from above (E <= 1)
  double device = 0;        // the integral from the device's values
  double model = 0;         // the same rule over the reference at the inputs the device saw
  double quadrature = 0, inputRounding = 0, implementation = 0;
  uint64_t samples = 0, outsideInterval = 0, deviceNonFinite = 0;
  double tolerance() const {
    const double t = quadrature + inputRounding + implementation;
    return std::isnan(t) ? INFINITY : t;
  }
  double deviation() const { return upperBound ? device - expected : std::fabs(device - expected); }
  // False when the precision table lets some node be anything (an fp16 overflow): the
  // integral then says nothing either way.
  bool conclusive() const { return std::isfinite(tolerance()); }
  bool holds() const { return conclusive() && std::isfinite(device) && deviation() <= tolerance(); }
};

struct CountCheck {
  std::string property, at;
  uint64_t samples = 0;
  uint64_t violations = 0;       // device results breaking the property beyond the allowance
  uint64_t admitted = 0;         // non-negativity: negative, but the precision table allows it
  uint64_t deviceNonFinite = 0;  // counted; a violation only where the precision table forbids it
  uint64_t unstable = 0;         // of those, where the model is finite: a stability finding (check's)
  double worst = 0;              // reciprocity: largest |f(v,l) - f(l,v)| / allowance
  double modelAsymmetry = 0;     // reciprocity: the model's own, relative (input rounding only)
  bool modelHolds = true;        // the model itself has the property on these vectors
  bool holds() const { return violations == 0 && modelHolds; }
};

// The model's own reciprocity is measured on the pairs normalized in double, where v.h and
// l.h agree to ~1e-16; the terms amplify that by at most ~1e3 on the pairs sampled (the
// worst, Kelemen's 1 / (v.h)^2, at v.h >= 1e-3 since n.v, n.l >= 1e-3). 1e-9 leaves a factor
// 1e4 over that; a non-reciprocal model (the lecture's max(n.v, n.l) denominator) is off by O(1).
constexpr double kModelReciprocity = 1e-9;

class PropertyRun {
 public:
  PropertyRun(PropertyTarget target, backends::Backend& backend);
  ~PropertyRun();
  const PropertyTarget& target() const;

  IntegralCheck normalizationOfD(double roughness);
  IntegralCheck weakWhiteFurnace(double roughness, double mu);
  IntegralCheck directionalAlbedo(double roughness, double mu);  // F = 1: f0 = 1, metalness 1
  CountCheck reciprocity(uint64_t pairs, uint64_t seed);
  CountCheck nonNegativity(uint64_t vectors, uint64_t seed);

 private:
  struct State;
  std::unique_ptr<State> s_;
};

// The standard measurement points: what `brdfgen properties` runs and the suite tests.
// Without a term probe (PropertyTarget::hasProbe) only the properties of brdf_direct itself
// are measured: non-negativity, reciprocity, directional albedo.
struct PropertyPoints {
  std::vector<double> roughness = {0.25, 0.5, 1.0};
  std::vector<double> mu = {0.1, 0.5, 0.9};
  uint64_t vectors = 20000, seed = 1;
};

struct PropertyRow {
  const char* property = "";  // "reciprocity", ...
  Claim claim;
  bool isIntegral = false;
  IntegralCheck integral;
  CountCheck count;
  bool conclusive() const { return !isIntegral || integral.conclusive(); }
  bool holds() const { return isIntegral ? integral.holds() : count.holds(); }
  bool failsClaim() const { return claim.claimed && conclusive() && !holds(); }
};

std::vector<PropertyRow> measureProperties(PropertyRun& run, const PropertyPoints& points = {});

}  // namespace brdfgen::conformance
