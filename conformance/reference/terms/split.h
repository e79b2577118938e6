// Reference diffuse/specular energy splits, one per templates/split/*.tmpl.
#pragma once
#include "conformance/reference/math.h"

namespace brdfgen::ref {

// DiffuseEnergyConserve: diffuse (1 - F)(1 - metalness) [the lecture].
template <class T>
Vec3<T> DiffuseEnergyConserve(T diffuse, const Vec3<T>& F, T metalness) {
  return diffuse * (1.0 - F) * (1.0 - metalness);
}

// DiffuseGltf: diffuse (1 - F_dielectric(IOR 1.5)) (1 - metalness) [glTF 2.0, Appendix B].
template <class T>
Vec3<T> DiffuseGltf(T diffuse, T VdotH, T metalness) {
  T Fdielectric = 0.04 + (1.0 - T(0.04)) * pow(1.0 - VdotH, T(5.0));
  T w = diffuse * (1.0 - Fdielectric) * (1.0 - metalness);
  return Vec3<T>(w, w, w);
}

// DiffuseMetalness: diffuse (1 - metalness), no Fresnel weight [Karis 2013; Filament].
template <class T>
Vec3<T> DiffuseMetalness(T diffuse, T metalness) {
  T w = diffuse * (1.0 - metalness);
  return Vec3<T>(w, w, w);
}

}  // namespace brdfgen::ref
