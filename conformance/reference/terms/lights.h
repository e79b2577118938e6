// Reference punctual lights, one per templates/lights/*.tmpl, same names, same steps: for
// double (the model) and Interval<F> (what a conforming device may return). No branches on
// computed values: the templates use max/min/saturate, so the interval model follows both
// sides of every threshold.
#pragma once
#include "conformance/reference/math.h"

namespace brdfgen::ref {

// Falloff_Distance: saturate(1 - (d / range)^4)^2 / max(d^2, 1e-4) [Karis 2013, eq. 9;
// Filament's getSquareFalloffAttenuation / getDistanceAttenuation, 1e-4 = (1 cm)^2].
template <class T>
T Falloff_Distance(T distanceSquare, T range) {
  T factor = distanceSquare / (range * range);
  T window = saturate(1.0 - factor * factor);
  return (window * window) / max(distanceSquare, T(1e-4));
}

// Falloff_Spot: saturate(cd * scale + offset)^2, scale = 1 / max(cosInner - cosOuter, 1/1024),
// offset = -cosOuter * scale [Filament, getAngleAttenuation].
template <class T>
T Falloff_Spot(T cd, T cosInner, T cosOuter) {
  T scale = 1.0 / max(cosInner - cosOuter, T(0.0009765625));
  T offset = -cosOuter * scale;
  T attenuation = saturate(cd * scale + offset);
  return attenuation * attenuation;
}

// Light_Directional: l = -direction, radiance color * intensity.
template <class T>
Vec3<T> Light_Directional(const Vec3<T>& direction, const Vec3<T>& color, T intensity, Vec3<T>& l) {
  l = -direction;
  return color * intensity;
}

// Light_Point: l = toLight / max(|toLight|, 1 cm), radiance color * intensity * Falloff_Distance.
template <class T>
Vec3<T> Light_Point(const Vec3<T>& toLight, const Vec3<T>& color, T intensity, T range, Vec3<T>& l) {
  T distanceSquare = dot(toLight, toLight);
  l = toLight * rsqrt(max(distanceSquare, T(1e-4)));
  return color * (intensity * Falloff_Distance(distanceSquare, range));
}

// Light_Spot: Light_Point times Falloff_Spot(dot(spotDirection, -l), cosInner, cosOuter).
template <class T>
Vec3<T> Light_Spot(const Vec3<T>& toLight, const Vec3<T>& spotDirection, const Vec3<T>& color, T intensity, T range,
                   T cosInner, T cosOuter, Vec3<T>& l) {
  Vec3<T> radiance = Light_Point(toLight, color, intensity, range, l);
  return radiance * Falloff_Spot(dot(spotDirection, -l), cosInner, cosOuter);
}

}  // namespace brdfgen::ref
