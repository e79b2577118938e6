// Reference geometry / visibility terms, one per templates/geometry/*.tmpl.
#pragma once
#include "conformance/reference/math.h"

namespace brdfgen::ref {

// G_SchlickGGX: Schlick G1 with k = (r + 1)^2 / 8 [Karis 2013].
template <class T>
T G_SchlickGGX(T NdotX, T roughness) {
  T k = pow(roughness + 1.0, T(2.0)) / 8.0;
  return NdotX / (NdotX * (1.0 - k) + k);
}

}  // namespace brdfgen::ref
