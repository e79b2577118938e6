// Spellings of the same BRDF: axis values (and one spelling the key does not fix) that
// compute the same function in exact arithmetic on the contract's domain (unit n, v, l;
// roughness, metalness in [0, 1]; albedo, f0 in [0, 1]^3). An engine's include may use any
// of them for a preset; `check --include` admits the hull of their intervals
// (docs/tolerance.md, "Equivalent spellings"). Each claim is tested on the model
// (conformance/tests/test_equivalence.cpp).
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/variant_key.h"

namespace brdfgen {

struct Equivalence {
  // axisSwap: a key whose `axis` is `from` may be written as `to` (with `toParam`).
  // halfAngle: v.h written as l.h. hammonMix: Hammon's denominator written as
  // mix(2 n.v n.l, n.v + n.l, alpha) (only where `axis` is `from`).
  // cosineMaxZero: saturate(n.h) written as max(n.h, 0); a spelling of its own, never combined
  // with the others (model/equivalence.cpp says why).
  enum class Kind { axisSwap, halfAngle, hammonMix, cosineMaxZero };
  Kind kind;
  std::string_view name;  // as printed when a vector needed it
  std::string_view why;   // why the two are equal in exact arithmetic
  std::optional<Axis> axis;
  std::string_view from, to;
  std::optional<double> toParam;
  // not where the key's `unlessAxis` is `unlessValue` (the two then differ on the domain)
  std::optional<Axis> unlessAxis;
  std::string_view unlessValue;
  // Where on the contract's domain the two are equal. The domain holds backfacing views (n.v < 0
  // with n.l > 0), where h leans away from n: a spelling that reads n.h through saturate and
  // one that reads |n x h|^2 part there. The judge admits the other spelling only on vectors
  // inside the condition (holdsAt).
  enum class Holds { everywhere, nDotHNonNegative };
  Holds holds = Holds::everywhere;
};
const std::vector<Equivalence>& equivalences();

// Whether `condition` holds for the inputs n, v, l (as the vector stores them, before any
// rounding of the shader's arithmetic).
bool holdsAt(Equivalence::Holds condition, const double n[3], const double v[3], const double l[3]);
std::string_view describe(Equivalence::Holds condition);

// One alternative spelling of a key: the key it is written as, and the spellings the key
// does not fix.
struct Spelled {
  std::string label;  // e.g. "ndf=ggx + l.h for v.h"
  VariantKey key;
  bool halfAngleFromL = false;
  bool hammonMix = false;
  bool cosineMaxZero = false;
  std::vector<Equivalence::Holds> holds;  // the conditions of its equivalences other than `everywhere`
};
// Every combination of the equivalences that apply to `key`, except the key itself, in a
// fixed order. `key` must be valid and resolved; so is every returned key.
std::vector<Spelled> equivalentSpellings(const VariantKey& key);

}  // namespace brdfgen
