// The spellings of brdf_direct's blends that the key's own rows do not fix: the metalness split
// of the diffuse lobe, the blend of the dielectric and the metal lobe, and the association of
// the specular's product. Each is the key's function in exact arithmetic on the whole domain
// (plain algebra: no condition), and engines write every one of them, but in fp16 they round
// apart: x + (y - x) a, one legal lowering of mix(x, y, a), is x - x a, which with a near 1
// loses 2^-11 / (1 - a) of x - x a. `check --include` admits the hull of the forms' intervals
// (conformance/judge/verdict.cpp; docs/tolerance.md, "Spellings of a blend"); a driver running
// brdfgen's own include is held to the include's own spelling. The lanes judge evaluates the
// forms on Lanes<F> too (model/lanes/blend.h's roundingOf; judge_lanes.h's blendHull), so the
// plain functions here are forced inline: the lanes' units must define no code of their own
// outside their width's namespace.
#pragma once
#include <cmath>
#include <vector>

#include "model/brdf_direct.h"
#include "model/interval.h"

namespace brdfgen::ref {

// The error of the one rounding that gave a value in x's range: none in double (the model's
// exact arithmetic), and for an interval of the format's values at most one ULP at its largest
// magnitude (faithful rounding; 1 + tLooseness ULPs in the warn tier; below the smallest normal,
// what flushing to zero loses), as an exact interval [-u, u].
BRDFGEN_INLINE double roundingOf(double) { return 0.0; }
template <Format F>
Interval<F> roundingOf(const Interval<F>& x) {
  const double m = std::fmax(std::fabs(x.lo), std::fabs(x.hi));
  if (!std::isfinite(m) || x.nan) return Interval<F>::unbounded(true);
  double u = (1.0 + tLooseness) * quantum(m, F);
  const bool reachesSubnormal = x.lo <= 0 ? x.hi >= -traits(F).minNormal() : x.lo < traits(F).minNormal();
  if (reachesSubnormal) u = std::fmax(u, std::fmin(m, traits(F).minNormal()));
  return Interval<F>::exact(-u, u);
}
template <class T>
Vec3<T> roundingOf(const Vec3<T>& v) {
  return Vec3<T>(roundingOf(v.x), roundingOf(v.y), roundingOf(v.z));
}

// The split rows that multiply the diffuse lobe by 1 - metalness last, with no other row reading
// metalness (BlendSpellings' test checks it bit for bit): the forms below start from that. A split
// value not listed gets no split or lobe forms (its own spelling only) until it is checked.
BRDFGEN_INLINE bool splitMultipliesLast(const VariantKey& key) {
  return key.is(Axis::split, "metalness") || key.is(Axis::split, "lecture") || key.is(Axis::split, "gltf");
}

// Whether the specular is the plain product D V F n.l: the plan's spec row is denom=visibility's
// own template (not a multiscatter row, which multiplies the product by a factor of its own, nor
// another V-form assembly with a guard of its own).
BRDFGEN_INLINE bool specIsProduct(const TermPlan& plan) {
  return plan[Slot::spec] && plan[Slot::spec]->templateName == "Spec_Visibility";
}

// Whether the key has a blend to spell: a metalness split of a diffuse lobe, or D V F n.l.
BRDFGEN_INLINE bool hasBlendSpellings(const TermPlan& plan, const VariantKey& key) {
  return (plan.has(Slot::diffuse) && splitMultipliesLast(key)) || specIsProduct(plan);
}

// Every form of brdf_direct's result, the key's own first. With the diffuse lobe's unsplit value
// c (what the split row computes at metalness 0: the rows multiply c by 1 - metalness last, and
// no other row reads metalness) and m the metalness:
// - the split c (1 - m), also written c - c m (= mix(c, 0, m) lowered as x + (y - x) a; its
//   other lowering c (1 - m) + 0 m is the first form, adding an exact 0), evaluated as
//   c (1 - m) - (the rounding of c m);
// - the lobe blend mix(A, B, m) of the dielectric lobe A = c albedo + spec and the metal lobe
//   B = spec, in both of mix's lowerings, A (1 - m) + B m and A + (B - A) m, the last evaluated
//   as A - (c albedo + the rounding of A) m;
// - the specular's product D V F n.l (denom=visibility) as (D V) F n.l (the template's),
//   (D F) V n.l and D (V F) n.l (F (D V) is the first: a product rounds the same either way round).
// visit(form) for each form, the key's own first (no heap: the lanes' values are over-aligned,
// which a std::vector of them need not respect).
template <class T, class Visit>
void forEachBlendForm(const TermPlan& plan, const VariantKey& key, const Inputs<T>& in, Spelling spelling,
                      Visit&& visit) {
  const Locals<T> L = brdf_locals(plan, key, in, spelling);
  Vec3<T> specs[3] = {L.spec, L.spec, L.spec};
  int nspecs = 1;
  if (specIsProduct(plan)) {
    specs[nspecs++] = (L.D * L.F) * L.V * L.NdotL;
    specs[nspecs++] = L.D * (L.F * L.V) * L.NdotL;
  }
  if (!plan.has(Slot::diffuse)) {
    for (int k = 0; k < nspecs; ++k) visit(specs[k]);
    return;
  }
  if (!splitMultipliesLast(key)) {
    for (int k = 0; k < nspecs; ++k) visit(L.diffuse * in.albedo + specs[k]);
    return;
  }
  Inputs<T> dielectric = in;
  dielectric.metalness = T(0.0);
  const Vec3<T> c = brdf_locals(plan, key, dielectric, spelling).diffuse;
  const T m = in.metalness;
  // The two forms that cancel are written so that no operand's width counts twice (in
  // interval arithmetic c - c m would take c's width (1 + m) times, where the device's c' - c' m
  // spreads by (1 - m) of it): c' - fl(c' m) is exactly c' (1 - m) less the rounding of c' m,
  // and with a = fl(x + s) the dielectric lobe, s - a is exactly -(x + the rounding of a).
  const Vec3<T> splitWritten = c * (1.0 - m) - roundingOf(c * m);
  for (int k = 0; k < nspecs; ++k) {
    const Vec3<T>& s = specs[k];
    visit(L.diffuse * in.albedo + s);
    visit(splitWritten * in.albedo + s);
    const Vec3<T> x = c * in.albedo;
    const Vec3<T> a = x + s;
    visit(a * (1.0 - m) + s * m);
    visit(a - (x + roundingOf(a)) * m);
  }
}
template <class T>
std::vector<Vec3<T>> blendForms(const TermPlan& plan, const VariantKey& key, const Inputs<T>& in,
                                Spelling spelling = {}) {
  std::vector<Vec3<T>> out;
  forEachBlendForm(plan, key, in, spelling, [&](const Vec3<T>& f) { out.push_back(f); });
  return out;
}

}  // namespace brdfgen::ref
