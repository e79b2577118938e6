// Reference specular assemblies (how the Cook-Torrance denominator is guarded), one per
// templates/denom/*.tmpl.
#pragma once
#include "conformance/reference/math.h"

namespace brdfgen::ref {

// Spec_MaxNdotVNdotL: D F G / (4 max(n.v, n.l)) with unsaturated dots [the lecture].
template <class T>
Vec3<T> Spec_MaxNdotVNdotL(T D, const Vec3<T>& F, T G, T rawNdotV, T rawNdotL) {
  return (D * F * G) / (4.0 * max(rawNdotV, rawNdotL));
}

}  // namespace brdfgen::ref
