// Reference Fresnel terms, one per templates/fresnel/*.tmpl.
#pragma once
#include "conformance/reference/math.h"

namespace brdfgen::ref {

// F_Schlick: f0 + (f90 - f0) (1 - v.h)^5 [Schlick 1994].
template <class T>
Vec3<T> F_Schlick(T VdotH, const Vec3<T>& f0, T f90) {
  return f0 + (f90 - f0) * pow(1.0 - VdotH, T(5.0));
}

// F_SchlickSG: f0 + (f90 - f0) 2^((-5.55473 v.h - 6.98316) v.h) [Karis 2013].
template <class T>
Vec3<T> F_SchlickSG(T VdotH, const Vec3<T>& f0, T f90) {
  return f0 + (f90 - f0) * exp2((-5.55473 * VdotH - 6.98316) * VdotH);
}

// F_DielectricExact: exact unpolarized dielectric Fresnel, eta from f0 per channel,
// written in t = 1 - sqrt(f0) [Cook & Torrance 1982; Walter et al. 2007].
template <class T>
Vec3<T> F_DielectricExact(T VdotH, const Vec3<T>& f0) {
  T c = VdotH;
  Vec3<T> t = 1.0 - Vec3<T>(sqrt(f0.x), sqrt(f0.y), sqrt(f0.z));
  Vec3<T> q2 = 4.0 * (1.0 - t) + c * c * t * t;
  Vec3<T> q(sqrt(q2.x), sqrt(q2.y), sqrt(q2.z));
  Vec3<T> a = (q - c * t) / (q + c * t);
  Vec3<T> b = (c * q - (1.0 - c * c) * t) / (c * q + (1.0 - c * c) * t);
  return 0.5 * a * a * (1.0 + b * b);
}

// F90_FromF0: saturate(dot(f0, 50 * 0.33)) [Schuler 2009; Filament].
template <class T>
T F90_FromF0(const Vec3<T>& f0) {
  T k = T(50.0) * T(0.33);
  return saturate(dot(f0, Vec3<T>(k, k, k)));
}

}  // namespace brdfgen::ref
