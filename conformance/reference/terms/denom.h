// Reference specular assemblies (how the Cook-Torrance denominator is guarded), one per
// templates/denom/*.tmpl. Each returns the cosine-weighted specular (radiance for a unit light).
#pragma once
#include "conformance/reference/math.h"

namespace brdfgen::ref {

// Spec_MaxNdotVNdotL: D F G / (4 max(n.v, n.l)) with unsaturated dots [the lecture].
template <class T>
Vec3<T> Spec_MaxNdotVNdotL(T D, const Vec3<T>& F, T G, T rawNdotV, T rawNdotL) {
  return (D * F * G) / (4.0 * max(rawNdotV, rawNdotL));
}

// Spec_Clamped: D F G / max(4 n.v n.l, eps) * n.l [Cook & Torrance 1982].
template <class T>
Vec3<T> Spec_Clamped(T D, const Vec3<T>& F, T G, T NdotV, T NdotL, T eps) {
  return (D * F * G) / max(4.0 * NdotV * NdotL, eps) * NdotL;
}

// Spec_Visibility: D V F n.l [Heitz 2014; Filament; glTF 2.0].
template <class T>
Vec3<T> Spec_Visibility(T D, const Vec3<T>& F, T V, T NdotL) {
  return (D * V) * F * NdotL;
}

}  // namespace brdfgen::ref
