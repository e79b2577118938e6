// The reference brdf_direct: templates/brdf_direct.tmpl in C++, for any scalar (double for
// the model's value, Interval<F> for what a conforming device may return). The slot
// expressions come from gen/terms.def, the same tokens the emitter writes into the shader.
#pragma once
#include <optional>

#include "conformance/reference/math.h"
#include "conformance/reference/terms/denom.h"
#include "conformance/reference/terms/diffuse.h"
#include "conformance/reference/terms/fresnel.h"
#include "conformance/reference/terms/geometry.h"
#include "conformance/reference/terms/ndf.h"
#include "conformance/reference/terms/split.h"
#include "gen/terms.h"

namespace brdfgen::ref {

template <class T>
struct Inputs {
  Vec3<T> n, v, l, albedo;
  T roughness{}, metalness{};
  Vec3<T> f0;
};

// Spellings of the same function that the shader's own terms.def rows do not fix: an
// include may write them either way and compute the same BRDF in exact arithmetic on the
// contract's domain (unit n, v, l). gen/equivalence.h declares them; the include-mode
// judge takes the hull over them (docs/tolerance.md, "Equivalent spellings").
struct Spelling {
  // v.h and l.h are equal for unit v and l (h bisects them): Filament evaluates Fresnel,
  // Burley and the glTF mix at l.h.
  bool halfAngleFromL = false;
  // Hammon's denominator n.l (n.v (1 - a) + a) + n.v (n.l (1 - a) + a) written as
  // mix(2 n.v n.l, n.v + n.l, a), as Filament does (g=smith-correlated-fast only).
  bool hammonMix = false;
};

// Every local of brdf_direct.tmpl, as the shader computes them (unset slots stay zero).
template <class T>
struct Locals {
  Vec3<T> h, F, spec, diffuse;
  T NdotH{}, NdotL{}, VdotH{}, NdotV{}, r{}, alpha{}, a2{}, D{}, f90{}, G{}, V{}, Fd{};
};

template <class T>
Locals<T> brdf_locals(const TermPlan& plan, const VariantKey& key, const Inputs<T>& in, Spelling spelling = {}) {
  using real = T;
  using real3 = Vec3<T>;
  const real3 n = in.n, v = in.v, l = in.l, albedo = in.albedo, f0 = in.f0;
  const real roughness = in.roughness, metalness = in.metalness;
  real3 h = normalize(v + l);
  real NdotH = saturate(dot(n, h));
  real NdotL = saturate(dot(n, l));
  real VdotH = saturate(dot(spelling.halfAngleFromL ? l : v, h));
  real NdotV{}, r{}, alpha{}, a2{}, D{}, f90{}, G{}, V{}, Fd{};
  real3 F, spec, diffuse;
  for (const TermRow* row : plan.rows) {
    if (!row) continue;
    [[maybe_unused]] const real param = real(key[row->axis].param.value_or(0.0));
    switch (row->id) {
#define BRDF_TERM(axis, value, tmpl, slot, expr) \
  case __LINE__:                                 \
    slot = expr;                                 \
    break;
#include "gen/terms.def"
#undef BRDF_TERM
      default:
        break;
    }
    // Hammon's sum re-spelled as mix() right after the plan's G or V row: the rows after it
    // (spec, diffuse; plan.rows is in evaluation order) read the re-spelled value.
    if (spelling.hammonMix && (row->slot == Slot::G || row->slot == Slot::V) &&
        key.is(Axis::g, "smith-correlated-fast")) {
      const real sum = mix(2.0 * NdotV * NdotL, NdotV + NdotL, alpha);
      if (row->slot == Slot::V) V = 0.5 / sum;
      if (row->slot == Slot::G) G = 2.0 * NdotV * NdotL / sum;
    }
  }
  (void)albedo;
  return {h, F, spec, diffuse, NdotH, NdotL, VdotH, NdotV, r, alpha, a2, D, f90, G, V, Fd};
}

template <class T>
Vec3<T> brdf_direct(const TermPlan& plan, const VariantKey& key, const Inputs<T>& in, Spelling spelling = {}) {
  const Locals<T> L = brdf_locals(plan, key, in, spelling);
  if (plan.has(Slot::diffuse)) return L.diffuse * in.albedo + L.spec;
  return L.spec;
}

// What the term probe (conformance/properties/term_probe.h) makes brdf_direct return:
// (D, G, F.x), or (D, V, F.x) for the variants that compute V = G / (4 n.v n.l) instead.
template <class T>
Vec3<T> brdf_terms(const TermPlan& plan, const VariantKey& key, const Inputs<T>& in, Spelling spelling = {}) {
  const Locals<T> L = brdf_locals(plan, key, in, spelling);
  return {L.D, plan.has(Slot::G) ? L.G : L.V, L.F.x};
}

}  // namespace brdfgen::ref
