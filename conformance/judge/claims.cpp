#include "conformance/judge/claims.h"

namespace brdfgen::conformance {

namespace {
bool smithGgx(const VariantKey& k) {
  return (k.is(Axis::ndf, "ggx") || k.is(Axis::ndf, "ggx-lagrange")) &&
         (k.is(Axis::g, "smith-separable") || k.is(Axis::g, "smith-correlated"));
}
}  // namespace

Claims claimsOf(const VariantKey& k) {
  Claims c;
  c.nonNegative = {true, "every term is a product, quotient or power of non-negative quantities on the hemisphere"};

  if (!k.is(Axis::multiscatter, "none"))
    c.reciprocal = {false, "multiscatter=" + k[Axis::multiscatter].value +
                               ": the compensation 1 + f0 (1 / E(n.v) - 1) reads n.v and not n.l"};
  else if (k.is(Axis::denom, "max-ndotv-ndotl"))
    c.reciprocal = {false, "denom=max-ndotv-ndotl: f = D F G / (4 max(n.v, n.l) n.l) is not symmetric in v and l"};
  else if (!k.is(Axis::ndotv, "saturate"))
    c.reciprocal = {false, "ndotv=" + k[Axis::ndotv].value + " guards n.v but not n.l"};
  else
    c.reciprocal = {true, "every term is symmetric in v and l (h, v.h = l.h, and n.v, n.l enter alike)"};

  if (k.is(Axis::ndf, "ggx-urp"))
    c.normalizedD = {false, "ndf=ggx-urp is pi D (Unity's light units, no 1/pi): it integrates to pi"};
  else if (!k.is(Axis::dclamp, "none"))
    c.normalizedD = {false,
                     "dclamp=" + k[Axis::dclamp].value +
                         " cuts D where it acts (near the peak at low roughness): D integrates to less than 1 there"};
  else
    c.normalizedD = {true, "ndf=" + k[Axis::ndf].value + " is normalized in projected area for every alpha"};

  if (smithGgx(k) && (k.is(Axis::ndotv, "abs-eps") || k.is(Axis::ndotv, "saturate-eps")))
    c.weakFurnace = {
        false, "ndotv=" + k[Axis::ndotv].value + " evaluates G1 at n.v + eps: the furnace is off by O(eps / n.v)"};
  else if (smithGgx(k) && !k.is(Axis::dclamp, "none"))
    c.weakFurnace = {false,
                     "dclamp=" + k[Axis::dclamp].value + " cuts D, so the furnace falls short of 1 where it acts"};
  else if (smithGgx(k) && !k.is(Axis::vclamp, "none"))
    c.weakFurnace = {false,
                     "vclamp=" + k[Axis::vclamp].value + " cuts V, so the furnace falls short of 1 where it acts"};
  else if (smithGgx(k))
    c.weakFurnace = {true, "g=" + k[Axis::g].value + " is built on GGX's exact Smith G1, and D is GGX"};
  else
    c.weakFurnace = {false, k.is(Axis::ndf, "ggx") || k.is(Axis::ndf, "ggx-lagrange")
                                ? "g=" + k[Axis::g].value + " approximates (or is not) Smith's G1 for GGX"
                                : "ndf=" + k[Axis::ndf].value + " with g=" + k[Axis::g].value +
                                      ": the G is not the Smith G1 of this D"};

  // Weak furnace + G2 <= G1, and every denom guard only lowers the lobe: max(n.v, n.l) >= n.v,
  // max(4 n.v n.l, eps) >= 4 n.v n.l; a larger n.v (clamp-min, abs-eps, saturate-eps) lowers
  // G1(n.v)/n.v; dclamp and vclamp (a floor under a denominator, a cap) only lower D and V.
  if (smithGgx(k) && !k.is(Axis::multiscatter, "none"))
    c.energyBounded = {false, "multiscatter=" + k[Axis::multiscatter].value +
                                  " divides by a fit of the directional albedo: where the fit is below the true "
                                  "albedo the compensated lobe exceeds 1"};
  else if (smithGgx(k))
    c.energyBounded = {true, "exact Smith G with GGX; every denom, n.v, D and V guard only lowers the lobe"};
  else
    c.energyBounded = {false, "g=" + k[Axis::g].value + " with ndf=" + k[Axis::ndf].value +
                                  " has no Smith bound (single scattering may gain energy)"};
  return c;
}

}  // namespace brdfgen::conformance
