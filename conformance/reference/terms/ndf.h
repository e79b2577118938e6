// Reference normal distributions, one per templates/ndf/*.tmpl, same names, same steps.
#pragma once
#include "conformance/reference/math.h"

namespace brdfgen::ref {

// D_GGX: Trowbridge-Reitz / GGX [Walter et al. 2007], as the lecture writes it.
template <class T>
T D_GGX(T NdotH, T a2) {
  T NdotH2 = NdotH * NdotH;
  T denomToSquare = NdotH2 * (a2 - 1.0) + 1.0;
  return a2 / (PI * denomToSquare * denomToSquare);
}

// D_GGXLagrange: GGX as k^2 / pi, k = alpha / (|n x h|^2 + (n.h alpha)^2) [Filament].
template <class T>
T D_GGXLagrange(const Vec3<T>& n, const Vec3<T>& h, T NdotH, T alpha) {
  Vec3<T> NxH = cross(n, h);
  T a = NdotH * alpha;
  T k = alpha / (dot(NxH, NxH) + a * a);
  return k * k * (1.0 / T(PI));
}

// D_Beckmann: exp(-tan^2 / a2) / (pi a2 (n.h)^4), (n.h)^2 >= 2^-7 [Walter et al. 2007].
template <class T>
T D_Beckmann(T NdotH, T a2) {
  T NdotH2 = max(NdotH * NdotH, T(0.0078125));
  T tail = exp((NdotH2 - 1.0) / (a2 * NdotH2)) / (NdotH2 * NdotH2);
  return tail / (PI * a2);
}

// D_BlinnPhong: (p + 2) / (2 pi) (n.h)^p, p = 2 / a2 - 2 [Blinn 1977; Walter et al. 2007].
template <class T>
T D_BlinnPhong(T NdotH, T a2) {
  T p = 2.0 / a2 - 2.0;
  return (p + 2.0) / (2.0 * T(PI)) * pow(NdotH, p);
}

}  // namespace brdfgen::ref
