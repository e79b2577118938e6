// Which physical properties a variant claims, and why (docs/properties.md). The property
// tests (properties.h) hold every claimed property to its tolerance on the device and
// report the unclaimed ones as measurements: a variant is not failed for a property its
// formulas never promised.
#pragma once
#include <string>

#include "model/variant_key.h"

namespace brdfgen::conformance {

struct Claim {
  bool claimed = false;
  std::string why;  // the axis values that make or break it
};

struct Claims {
  Claim nonNegative;    // f >= 0 on the hemisphere
  Claim reciprocal;     // f(v, l) = f(l, v)
  Claim normalizedD;    // integral of D(h) (n.h) dw_h = 1
  Claim weakFurnace;    // integral of D(h) G1(v, h) max(0, v.h) dw_h = n.v
  Claim energyBounded;  // E(v) = integral of f_r (n.l) dw_l <= 1 with F = 1
};

Claims claimsOf(const VariantKey& key);

}  // namespace brdfgen::conformance
