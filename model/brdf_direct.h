// The reference brdf_direct: templates/brdf_direct.tmpl in C++, for any scalar (double for
// the model's value, Interval<F> for what a conforming device may return). The slot
// expressions come from model/terms.def, the same tokens the emitter writes into the shader,
// and the term functions they call are the templates themselves (templates/<family>/*.tmpl,
// included into Terms<real> below through model/reference_terms.cmake): a term's body is
// written once, for the shader and the reference alike.
#pragma once
#include <optional>

#include "model/math.h"
#include "model/terms.h"

namespace brdfgen::ref {

template <class T>
struct Inputs {
  Vec3<T> n, v, l, albedo;
  T roughness{}, metalness{};
  Vec3<T> f0;
};

// Spellings of the same function that the shader's own terms.def rows do not fix: an
// include may write them either way and compute the same BRDF in exact arithmetic on the
// contract's domain (unit n, v, l). model/equivalence.h declares them; the include-mode
// judge takes the hull over them (docs/tolerance.md, "Equivalent spellings").
struct Spelling {
  // v.h and l.h are equal for unit v and l (h bisects them): Filament evaluates Fresnel,
  // Burley and the glTF mix at l.h.
  bool halfAngleFromL = false;
  // Hammon's denominator n.l (n.v (1 - a) + a) + n.v (n.l (1 - a) + a) written as
  // mix(2 n.v n.l, n.v + n.l, a), as Filament does (g=smith-correlated-fast only): the
  // spelling its templates give (templates/geometry/G_SmithGGXCorrelatedFast.tmpl).
  bool hammonMix = false;
  // n.h as max(n.h, 0), not clamped from above (model/equivalence.cpp, cosineMaxZero).
  bool cosineMaxZero = false;
};

// Every local of brdf_direct.tmpl, as the shader computes them (unset slots stay zero).
template <class T>
struct Locals {
  Vec3<T> h, F, spec, diffuse;
  T NdotH{}, NdotL{}, VdotH{}, NdotV{}, r{}, alpha{}, a2{}, D{}, f90{}, G{}, V{}, Fd{};
};

// Every term template as a member function of Terms<real>, real = double, Interval<F> or
// any scalar with the template vocabulary (model/auto_clamp.cpp's Nearest<F>). The
// vocabulary (model/vocabulary.def) is math.h's and interval.h's; PI is the include's
// brdf_PI, the literal 3.14159265358979 rounded to real, as the shader declares it (a member
// rather than a static: a static's initializer runs at start-up, on any CPU, and the judge's
// Lanes<F> is compiled for AVX2, conformance/judge/judge_lanes.cpp).
// The data members are brdf_direct's inputs and locals, the names terms.def's expressions
// read: row() computes one row's slot from them, as the shader's line does.
template <class T>
struct Terms {
  using real = T;
  using real3 = Vec3<T>;
  const real PI = real(ref::PI);

  real3 n, v, l, albedo, f0;
  real roughness{}, metalness{};
  real3 h, F, spec, diffuse;
  real NdotH{}, NdotL{}, VdotH{}, NdotV{}, r{}, alpha{}, a2{}, D{}, f90{}, G{}, V{}, Fd{};
  // The Spelling flags a template's {{flag: a = b}} lines read (model/template_forms.cmake).
  bool hammonMix = false;

#include "model/terms.inc"

  // The slot of one terms.def row; param is the row's axis parameter (clamp=perceptual:0.045).
  void row(const TermRow& row, [[maybe_unused]] real param) {
    switch (row.id) {
#define BRDF_TERM(axis, value, tmpl, slot, expr) \
  case __LINE__:                                 \
    slot = expr;                                 \
    break;
#include "model/terms.def"
#undef BRDF_TERM
      default: break;
    }
  }

  // brdf_direct's locals: the key's terms.def rows in evaluation order (plan.rows).
  Locals<T> locals(const TermPlan& plan, const VariantKey& key, const Inputs<T>& in, Spelling spelling) {
    n = in.n, v = in.v, l = in.l, albedo = in.albedo, f0 = in.f0;
    roughness = in.roughness, metalness = in.metalness;
    h = normalize(v + l);
    NdotH = spelling.cosineMaxZero ? max(dot(n, h), real(0.0)) : saturate(dot(n, h));
    VdotH = saturate(dot(spelling.halfAngleFromL ? l : v, h));
    hammonMix = spelling.hammonMix;
    for (const TermRow* termRow : plan.rows)
      if (termRow) row(*termRow, real(key[termRow->axis].param.value_or(0.0)));
    return {h, F, spec, diffuse, NdotH, NdotL, VdotH, NdotV, r, alpha, a2, D, f90, G, V, Fd};
  }
};

template <class T>
Locals<T> brdf_locals(const TermPlan& plan, const VariantKey& key, const Inputs<T>& in, Spelling spelling = {}) {
  return Terms<T>{}.locals(plan, key, in, spelling);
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
