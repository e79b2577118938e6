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

}  // namespace brdfgen::ref
