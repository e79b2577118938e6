// Reference geometry / visibility terms, one per templates/geometry/*.tmpl. A G_ function
// is the shadowing-masking G; its V_ sibling is G / (4 n.v n.l) with the dots cancelled.
#pragma once
#include "conformance/reference/math.h"

namespace brdfgen::ref {

// G_SchlickGGX: Schlick G1 with k = (r + 1)^2 / 8 [Karis 2013].
template <class T>
T G_SchlickGGX(T NdotX, T roughness) {
  T k = pow(roughness + 1.0, T(2.0)) / 8.0;
  return NdotX / (NdotX * (1.0 - k) + k);
}

// V_SchlickGGX: 1 / (4 (n.v (1 - k) + k) (n.l (1 - k) + k)), k = (r + 1)^2 / 8 [Karis 2013].
template <class T>
T V_SchlickGGX(T NdotV, T NdotL, T roughness) {
  T k = pow(roughness + 1.0, T(2.0)) / 8.0;
  return 0.25 / ((NdotV * (1.0 - k) + k) * (NdotL * (1.0 - k) + k));
}

// G_SchlickGGXIBL: Schlick G1 with k = alpha / 2 [Karis 2013].
template <class T>
T G_SchlickGGXIBL(T NdotX, T alpha) {
  T k = alpha / 2.0;
  return NdotX / (NdotX * (1.0 - k) + k);
}

// V_SchlickGGXIBL: the same with k = alpha / 2 [Karis 2013].
template <class T>
T V_SchlickGGXIBL(T NdotV, T NdotL, T alpha) {
  T k = alpha / 2.0;
  return 0.25 / ((NdotV * (1.0 - k) + k) * (NdotL * (1.0 - k) + k));
}

// G_SmithGGX: exact Smith G1 of GGX [Walter et al. 2007].
template <class T>
T G_SmithGGX(T NdotX, T a2) {
  return 2.0 * NdotX / (NdotX + sqrt(a2 + (1.0 - a2) * NdotX * NdotX));
}

// V_SmithGGX: separable Smith GGX visibility [Walter et al. 2007; Karis 2013].
template <class T>
T V_SmithGGX(T NdotV, T NdotL, T a2) {
  T smithV = NdotV + sqrt(a2 + (1.0 - a2) * NdotV * NdotV);
  T smithL = NdotL + sqrt(a2 + (1.0 - a2) * NdotL * NdotL);
  return 1.0 / (smithV * smithL);
}

// G_SmithGGXCorrelated: height-correlated Smith G2 of GGX [Heitz 2014].
template <class T>
T G_SmithGGXCorrelated(T NdotV, T NdotL, T a2) {
  T GGXV = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
  T GGXL = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
  return 2.0 * NdotV * NdotL / (GGXV + GGXL);
}

// V_SmithGGXCorrelated: 0.5 / (GGXV + GGXL) [Heitz 2014; Filament].
template <class T>
T V_SmithGGXCorrelated(T NdotV, T NdotL, T a2) {
  T GGXV = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
  T GGXL = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
  return 0.5 / (GGXV + GGXL);
}

// G_SmithGGXCorrelatedFast: Hammon's approximation [Hammon 2017; Filament].
template <class T>
T G_SmithGGXCorrelatedFast(T NdotV, T NdotL, T alpha) {
  T GGXV = NdotL * (NdotV * (1.0 - alpha) + alpha);
  T GGXL = NdotV * (NdotL * (1.0 - alpha) + alpha);
  return 2.0 * NdotV * NdotL / (GGXV + GGXL);
}

// V_SmithGGXCorrelatedFast: 0.5 / (GGXV + GGXL) [Hammon 2017; Filament].
template <class T>
T V_SmithGGXCorrelatedFast(T NdotV, T NdotL, T alpha) {
  T GGXV = NdotL * (NdotV * (1.0 - alpha) + alpha);
  T GGXL = NdotV * (NdotL * (1.0 - alpha) + alpha);
  return 0.5 / (GGXV + GGXL);
}

// G_Kelemen: n.v n.l / (v.h)^2 [Kelemen & Szirmay-Kalos 2001].
template <class T>
T G_Kelemen(T NdotV, T NdotL, T VdotH) {
  return NdotV * NdotL / (VdotH * VdotH);
}

// V_Kelemen: 1 / (4 (v.h)^2) [Kelemen & Szirmay-Kalos 2001].
template <class T>
T V_Kelemen(T VdotH) {
  return 0.25 / (VdotH * VdotH);
}

}  // namespace brdfgen::ref
