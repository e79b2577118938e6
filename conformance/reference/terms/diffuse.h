// Reference diffuse lobes, one per templates/diffuse/*.tmpl. Each returns the lobe
// already multiplied by n.l (radiance for a unit light), as brdf_direct sums it.
#pragma once
#include "conformance/reference/math.h"

namespace brdfgen::ref {

// Fd_LambertLecture: n.l, no 1/pi [the lecture].
template <class T>
T Fd_LambertLecture(T NdotL) {
  return NdotL;
}

}  // namespace brdfgen::ref
