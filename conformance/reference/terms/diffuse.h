// Reference diffuse lobes, one per templates/diffuse/*.tmpl. Each returns the lobe
// already multiplied by n.l (radiance for a unit light), as brdf_direct sums it.
#pragma once
#include "conformance/reference/math.h"

namespace brdfgen::ref {

// Fd_Lambert: n.l / pi [Lambert 1760].
template <class T>
T Fd_Lambert(T NdotL) {
  return NdotL / PI;
}

// Fd_LambertLecture: n.l, no 1/pi [the lecture].
template <class T>
T Fd_LambertLecture(T NdotL) {
  return NdotL;
}

// Fd_Burley: Disney diffuse with f90 = 0.5 + 2 r (v.h)^2, times n.l / pi [Burley 2012].
template <class T>
T Fd_Burley(T NdotV, T NdotL, T VdotH, T roughness) {
  T fd90 = 0.5 + 2.0 * roughness * VdotH * VdotH;
  T fl = 1.0 - NdotL;
  T fv = 1.0 - NdotV;
  T lightScatter = 1.0 + (fd90 - 1.0) * (fl * fl) * (fl * fl) * fl;
  T viewScatter = 1.0 + (fd90 - 1.0) * (fv * fv) * (fv * fv) * fv;
  return lightScatter * viewScatter * NdotL / PI;
}

// Fd_OrenNayar: Fujii's improved Oren-Nayar, sigma = r, times n.l [Fujii 2012].
template <class T>
T Fd_OrenNayar(T LdotV, T NdotV, T NdotL, T roughness) {
  T s = LdotV - NdotL * NdotV;
  T A = 1.0 / (PI + (0.5 * T(PI) - 2.0 / T(3.0)) * roughness);
  T B = roughness * A;
  T sOverT = NdotL * max(s, T(0.0)) / max(max(NdotL, NdotV), T(1e-4)) + NdotL * min(s, T(0.0));
  return A * NdotL + B * sOverT;
}

}  // namespace brdfgen::ref
