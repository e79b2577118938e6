#include "conformance/compare/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace brdfgen::compare::gt {
namespace {

Real Sqr(Real x) { return x * x; }
Real SafeSqrt(Real x) { return std::sqrt(std::max(x, Real(0))); }

// tan^2(theta) from cos(theta), as pbrt-v4's Tan2Theta: sin^2 / cos^2.
Real Tan2Theta(Real cosTheta) {
  const Real cos2Theta = Sqr(cosTheta);
  return std::max(Real(0), 1 - cos2Theta) / cos2Theta;
}

Real dot(const std::array<Real, 3>& a, const std::array<Real, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// f0 = 1 would make eta (and Gulbrandsen's k) infinite; one part in 1e9 below it changes
// F by at most 1e-9.
constexpr Real kMaxF0 = 1 - 1e-9L;

}  // namespace

Real D(Real cosTheta_h, Real alpha) {
  if (cosTheta_h <= 0) return 0;  // chi+(n.h)
  const Real tan2Theta = Tan2Theta(cosTheta_h);
  const Real alpha2 = Sqr(alpha);
  if (alpha2 == 0) return tan2Theta == 0 ? std::numeric_limits<Real>::infinity() : 0;
  const Real cos4Theta = Sqr(Sqr(cosTheta_h));
  return alpha2 / (kPi * cos4Theta * Sqr(alpha2 + tan2Theta));
}

Real Lambda(Real cosTheta, Real alpha) {
  const Real tan2Theta = Tan2Theta(cosTheta);
  if (std::isinf(tan2Theta)) return std::numeric_limits<Real>::infinity();
  return (std::sqrt(1 + Sqr(alpha) * tan2Theta) - 1) / 2;
}

Real G1(Real cosTheta, Real alpha) { return 1 / (1 + Lambda(cosTheta, alpha)); }

Real G2(Real cosTheta_v, Real cosTheta_l, Real alpha) {
  return 1 / (1 + Lambda(cosTheta_v, alpha) + Lambda(cosTheta_l, alpha));
}

Real FrDielectric(Real cosTheta_i, Real eta) {
  cosTheta_i = std::clamp(cosTheta_i, Real(-1), Real(1));
  if (cosTheta_i < 0) {  // light from inside: flip the interface
    eta = 1 / eta;
    cosTheta_i = -cosTheta_i;
  }
  // Snell's law for the transmitted direction
  const Real sin2Theta_i = 1 - Sqr(cosTheta_i);
  const Real sin2Theta_t = sin2Theta_i / Sqr(eta);
  if (sin2Theta_t >= 1) return 1;  // total internal reflection
  const Real cosTheta_t = SafeSqrt(1 - sin2Theta_t);
  const Real r_parl = (eta * cosTheta_i - cosTheta_t) / (eta * cosTheta_i + cosTheta_t);
  const Real r_perp = (cosTheta_i - eta * cosTheta_t) / (cosTheta_i + eta * cosTheta_t);
  return (Sqr(r_parl) + Sqr(r_perp)) / 2;
}

Real FrComplex(Real cosTheta_i, Complex eta) {
  cosTheta_i = std::clamp(cosTheta_i, Real(0), Real(1));
  const Real sin2Theta_i = 1 - Sqr(cosTheta_i);
  const Complex sin2Theta_t = sin2Theta_i / (eta * eta);
  const Complex cosTheta_t = std::sqrt(Real(1) - sin2Theta_t);
  const Complex r_parl = (eta * cosTheta_i - cosTheta_t) / (eta * cosTheta_i + cosTheta_t);
  const Complex r_perp = (cosTheta_i - eta * cosTheta_t) / (cosTheta_i + eta * cosTheta_t);
  return (std::norm(r_parl) + std::norm(r_perp)) / 2;
}

Real etaFromF0(Real f0) {
  // f0 = ((eta - 1) / (eta + 1))^2  =>  eta = (1 + sqrt f0) / (1 - sqrt f0)
  const Real s = std::sqrt(std::clamp(f0, Real(0), kMaxF0));
  return (1 + s) / (1 - s);
}

Complex gulbrandsenEta(Real r, Real g) {
  r = std::clamp(r, Real(0), kMaxF0);
  // n runs from n_max (g = 0: the dielectric through r, k = 0) to n_min (g = 1)
  const Real n_min = (1 - r) / (1 + r);
  const Real n_max = (1 + std::sqrt(r)) / (1 - std::sqrt(r));
  const Real n = g * n_min + (1 - g) * n_max;
  // k from requiring ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2) = r at normal incidence
  const Real k = SafeSqrt((r * Sqr(n + 1) - Sqr(n - 1)) / (1 - r));
  return {n, k};
}

Real F(Real cosTheta_d, Real f0, Real metalness) {
  Real dielectric = 0, conductor = 0;
  if (metalness < 1) dielectric = FrDielectric(cosTheta_d, etaFromF0(f0));
  if (metalness > 0) conductor = FrComplex(cosTheta_d, gulbrandsenEta(f0, kEdgeTint));
  return (1 - metalness) * dielectric + metalness * conductor;
}

Inputs fromRecord(const vectors::BrdfInput& in) {
  Inputs r;
  for (int c = 0; c < 3; ++c) {
    r.n[c] = in.n[c];
    r.v[c] = in.v[c];
    r.l[c] = in.l[c];
    r.albedo[c] = in.albedo[c];
    r.f0[c] = in.f0[c];
  }
  r.roughness = in.roughness;
  r.metalness = in.metalness;
  return r;
}

Radiance evaluate(const Inputs& in) {
  Radiance out;
  const Real cosTheta_v = dot(in.n, in.v), cosTheta_l = dot(in.n, in.l);
  if (!(cosTheta_v > 0 && cosTheta_l > 0)) return out;  // upper hemisphere only (NaN lands here too)

  std::array<Real, 3> h{in.v[0] + in.l[0], in.v[1] + in.l[1], in.v[2] + in.l[2]};
  const Real length = std::sqrt(dot(h, h));
  for (Real& c : h) c /= length;
  const Real cosTheta_h = dot(in.n, h);
  const Real cosTheta_d = dot(in.v, h);  // = l.h

  const Real alpha = Sqr(in.roughness);  // the usual remapping, unclamped
  const Real m = std::clamp(in.metalness, Real(0), Real(1));
  const Real DG = D(cosTheta_h, alpha) * G2(cosTheta_v, cosTheta_l, alpha);
  for (int c = 0; c < 3; ++c) {
    const Real Fc = F(cosTheta_d, in.f0[c], m);
    // f_r n.l = D G2 F / (4 n.v n.l) * n.l
    out.specular[c] = DG * Fc / (4 * cosTheta_v);
    out.diffuse[c] = in.albedo[c] / kPi * (1 - Fc) * (1 - m) * cosTheta_l;
  }
  return out;
}

}  // namespace brdfgen::compare::gt
