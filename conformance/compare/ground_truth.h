// The ground truth every variant's model error is measured against: single-scattering
// microfacet GGX, evaluated in long double, written the way pbrt-v4 writes it so each line
// can be read against its paper (docs/compare.md lists the choices and why).
#pragma once
#include <array>
#include <complex>

#include "conformance/vectors/vectors.h"

namespace brdfgen::compare::gt {

//   f_r(v, l) = D(h) G2(v, l) F(v.h) / (4 |n.v| |n.l|)                  specular [Walter et al. 2007]
//             + (albedo / pi) (1 - F(v.h)) (1 - metalness)               diffuse (Lambert, balanced)
//   D   Trowbridge-Reitz / GGX with alpha = roughness^2, no clamp          [Walter et al. 2007, eq. 33]
//   G2  height-correlated Smith, 1 / (1 + Lambda(v) + Lambda(l))           [Heitz 2014]
//   F   (1 - m) F_dielectric(eta) + m F_conductor(eta + i k), both derived from f0:
//       eta = (1 + sqrt f0) / (1 - sqrt f0)   (so that F_dielectric(0 deg) = f0)
//       (eta, k) from (r = f0, g = edge tint) [Gulbrandsen 2014], g = kEdgeTint
//
// The returned values are radiances for a unit light, as brdf_direct returns them:
// f_r times n.l. Both are zero where n.v <= 0 or n.l <= 0 (the BRDF lives on the upper
// hemisphere; pbrt-v4 returns 0 at exactly grazing too).

using Real = long double;
using Complex = std::complex<Real>;
using RGB = std::array<Real, 3>;

inline constexpr Real kPi = 3.141592653589793238462643383279502884L;

// Gulbrandsen's edge tint g, the same for the three channels: 1, the whitest edge through
// f0, because the BRDF inputs carry no edge colour and every preset's Fresnel goes to
// white at grazing (f90 = 1). docs/compare.md discusses the choice.
inline constexpr Real kEdgeTint = 1.0L;

// ---- Microfacet distribution ---------------------------------------------------------

// Trowbridge-Reitz / GGX D(h) for cos(theta_h) = n.h and alpha:
//   D = alpha^2 / (pi cos^4 (alpha^2 + tan^2)^2)   (= alpha^2 / (pi ((alpha^2 - 1) cos^2 + 1)^2)).
// alpha = 0 is a delta: 0 off the mirror direction, +inf on it.
Real D(Real cosTheta_h, Real alpha);

// Smith's Lambda for GGX [Heitz 2014, "Understanding the Masking-Shadowing Function"]: (-1 + sqrt(1 + alpha^2 tan^2(theta))) / 2.
Real Lambda(Real cosTheta, Real alpha);
// Smith masking G1 = 1 / (1 + Lambda) [Heitz 2014].
Real G1(Real cosTheta, Real alpha);
// Height-correlated masking-shadowing G2 = 1 / (1 + Lambda(v) + Lambda(l)) [Heitz 2014].
Real G2(Real cosTheta_v, Real cosTheta_l, Real alpha);

// ---- Fresnel ---------------------------------------------------------------------------

// Unpolarized Fresnel reflectance of a dielectric interface with relative index eta
// [pbrt-v4 FrDielectric]; cosTheta_i < 0 is light from inside.
Real FrDielectric(Real cosTheta_i, Real eta);
// Unpolarized Fresnel reflectance of a conductor with complex index eta = n + i k
// [pbrt-v4 FrComplex].
Real FrComplex(Real cosTheta_i, Complex eta);

// The dielectric index whose normal-incidence reflectance is f0.
Real etaFromF0(Real f0);
// Gulbrandsen 2014 ("Artist Friendly Metallic Fresnel", JCGT 3(4)): the complex
// index whose normal-incidence reflectance is r and whose edge tint is g.
Complex gulbrandsenEta(Real r, Real g);

// F at v.h for one channel: mix(F_dielectric, F_conductor, metalness), both through f0.
Real F(Real cosTheta_d, Real f0, Real metalness);

// ---- The BRDF ------------------------------------------------------------------------

struct Radiance {
  RGB specular{}, diffuse{};  // diffuse already multiplied by albedo
  RGB total() const { return {specular[0] + diffuse[0], specular[1] + diffuse[1], specular[2] + diffuse[2]}; }
};

struct Inputs {
  std::array<Real, 3> n{}, v{}, l{}, albedo{}, f0{};
  Real roughness = 0, metalness = 0;
};
Inputs fromRecord(const vectors::BrdfInput& in);

// Radiance toward v for a unit light from l. Directions are taken as given (the records
// hold unit vectors rounded to float); h is normalized here.
Radiance evaluate(const Inputs& in);
inline Radiance evaluate(const vectors::BrdfInput& in) { return evaluate(fromRecord(in)); }

}  // namespace brdfgen::compare::gt
