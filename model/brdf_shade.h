// The reference brdf_shade: templates/brdf_shade.tmpl in C++, the sum over a scene's lights
// of brdf_direct times the light's radiance, for T = double (the model) or Interval<F>. The
// unspecialized include is the model: a specialized include must agree with it.
#pragma once
#include <span>
#include <type_traits>

#include "model/brdf_direct.h"
#include "model/interval.h"

namespace brdfgen::ref {

// Precisions as in the include: brdf_Light and the surface position are 32-bit; the light
// vector (light position - surface position) is taken in 32 bits and converted to T at use,
// as is every other brdf_Light field.

// One brdf_Light, as the 32-bit floats the engine stores (exact in double).
struct LightRecord {
  int type = 0;  // 0 directional, 1 point, 2 spot
  double positionOrDirection[3]{}, color[3]{}, intensity = 0, direction[3]{}, range = 1, cosInner = 1, cosOuter = 0;
};

// The 32-bit type a T computes its light vectors in, and the conversion at use.
template <class T>
struct Wide {
  using type = T;
};  // double: the model; Interval<fp32>: itself
template <>
struct Wide<Interval16> {
  using type = Interval32;
};
template <class T>
T narrow(const typename Wide<T>::type& w) {
  if constexpr (std::is_same_v<T, typename Wide<T>::type>) {
    return w;
  } else {
    return T::rounded(w.lo, w.hi, w.nan, true, true);  // a conversion, correctly rounded either way
  }
}

template <class T>
struct ShadeInputs {
  Vec3<T> n, v, albedo, f0;
  T roughness{}, metalness{};
  double position[3]{};  // 32-bit
};

// The radiance one light delivers at the surface and its l (lights/Light_*.tmpl).
template <class T>
Vec3<T> lightRadiance(const LightRecord& L, const double position[3], Vec3<T>& l) {
  using W = typename Wide<T>::type;
  auto v3 = [](const double* x) { return Vec3<T>(T(x[0]), T(x[1]), T(x[2])); };
  const Vec3<T> toLight(narrow<T>(W(L.positionOrDirection[0]) - W(position[0])),
                        narrow<T>(W(L.positionOrDirection[1]) - W(position[1])),
                        narrow<T>(W(L.positionOrDirection[2]) - W(position[2])));
  const Vec3<T> color = v3(L.color);
  const T intensity = T(L.intensity);
  Terms<T> terms;  // lights/Light_*.tmpl
  switch (L.type) {
    case 0: return terms.Light_Directional(v3(L.positionOrDirection), color, intensity, l);
    case 1: return terms.Light_Point(toLight, color, intensity, T(L.range), l);
    default:
      return terms.Light_Spot(toLight, v3(L.direction), color, intensity, T(L.range), T(L.cosInner), T(L.cosOuter), l);
  }
}

// Lights in the order brdf_shade sums them (gen/scene.h orderedLights: by type).
template <class T>
Vec3<T> brdf_shade(const TermPlan& plan, const VariantKey& key, const ShadeInputs<T>& in,
                   std::span<const LightRecord> lights) {
  Vec3<T> sum(T(0.0), T(0.0), T(0.0));
  for (const LightRecord& L : lights) {
    Vec3<T> l;
    const Vec3<T> radiance = lightRadiance<T>(L, in.position, l);
    Inputs<T> d;
    d.n = in.n;
    d.v = in.v;
    d.l = l;
    d.albedo = in.albedo;
    d.roughness = in.roughness;
    d.metalness = in.metalness;
    d.f0 = in.f0;
    sum = sum + brdf_direct(plan, key, d) * radiance;
  }
  return sum;
}

}  // namespace brdfgen::ref
