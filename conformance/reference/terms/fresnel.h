// Reference Fresnel terms, one per templates/fresnel/*.tmpl.
#pragma once
#include "conformance/reference/math.h"

namespace brdfgen::ref {

// F_Schlick: f0 + (f90 - f0) (1 - v.h)^5 [Schlick 1994].
template <class T>
Vec3<T> F_Schlick(T VdotH, const Vec3<T>& f0, T f90) {
  return f0 + (f90 - f0) * pow(1.0 - VdotH, T(5.0));
}

}  // namespace brdfgen::ref
