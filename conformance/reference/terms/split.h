// Reference diffuse/specular energy splits, one per templates/split/*.tmpl.
#pragma once
#include "conformance/reference/math.h"

namespace brdfgen::ref {

// DiffuseEnergyConserve: diffuse (1 - F)(1 - metalness) [the lecture].
template <class T>
Vec3<T> DiffuseEnergyConserve(T diffuse, const Vec3<T>& F, T metalness) {
  return diffuse * (1.0 - F) * (1.0 - metalness);
}

}  // namespace brdfgen::ref
