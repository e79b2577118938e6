// The spellings of brdf_direct's blends that the key's own rows do not fix: the metalness split
// of the diffuse lobe, the blend of the dielectric and the metal lobe, and the association of
// the specular's product. Each is the key's function in exact arithmetic on the whole domain
// (plain algebra: no condition), and engines write every one of them, but in fp16 they round
// apart: x + (y - x) a, one legal lowering of mix(x, y, a), is x - x a, which with a near 1
// loses 2^-11 / (1 - a) of x - x a. `check --include` admits the hull of the forms' intervals
// (conformance/verdict.cpp; docs/tolerance.md, "Spellings of a blend"); a driver running
// brdfgen's own include is held to the include's own spelling, and the lanes judge never
// evaluates these.
#pragma once
#include <vector>

#include "model/brdf_direct.h"

namespace brdfgen::ref {

// Whether the key has a blend to spell: a metalness split of a diffuse lobe, or D V F n.l.
inline bool hasBlendSpellings(const TermPlan& plan, const VariantKey& key) {
  return (plan.has(Slot::diffuse) && !key.is(Axis::split, "none")) || key.is(Axis::denom, "visibility");
}

// Every form of brdf_direct's result, the key's own first. With the diffuse lobe's unsplit value
// c (what the split row computes at metalness 0: the rows multiply c by 1 - metalness last, and
// no other row reads metalness) and m the metalness:
// - the split c (1 - m), also written c - c m (= mix(c, 0, m) lowered as x + (y - x) a; its
//   other lowering c (1 - m) + 0 m is the first form, adding an exact 0);
// - the lobe blend mix(A, B, m) of the dielectric lobe A = c albedo + spec and the metal lobe
//   B = spec, in both of mix's lowerings, A (1 - m) + B m and A + (B - A) m;
// - the specular's product D V F n.l (denom=visibility) as (D V) F n.l (the template's),
//   (D F) V n.l and D (V F) n.l (F (D V) is the first: a product rounds the same either way round).
template <class T>
std::vector<Vec3<T>> blendForms(const TermPlan& plan, const VariantKey& key, const Inputs<T>& in,
                                Spelling spelling = {}) {
  const Locals<T> L = brdf_locals(plan, key, in, spelling);
  std::vector<Vec3<T>> specs = {L.spec};
  if (key.is(Axis::denom, "visibility")) {
    specs.push_back((L.D * L.F) * L.V * L.NdotL);
    specs.push_back(L.D * (L.F * L.V) * L.NdotL);
  }
  if (!plan.has(Slot::diffuse)) return specs;
  std::vector<Vec3<T>> out;
  if (key.is(Axis::split, "none")) {
    for (const auto& s : specs) out.push_back(L.diffuse * in.albedo + s);
    return out;
  }
  Inputs<T> dielectric = in;
  dielectric.metalness = T(0.0);
  const Vec3<T> c = brdf_locals(plan, key, dielectric, spelling).diffuse;
  const T m = in.metalness;
  for (const auto& s : specs) {
    out.push_back(L.diffuse * in.albedo + s);
    out.push_back((c - c * m) * in.albedo + s);
    const Vec3<T> a = c * in.albedo + s;
    out.push_back(a * (1.0 - m) + s * m);
    out.push_back(a + (s - a) * m);
  }
  return out;
}

}  // namespace brdfgen::ref
