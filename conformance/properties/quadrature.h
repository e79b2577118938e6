// Quadrature over half-vectors for the property integrals: the midpoint rule on the unit
// square (xi, u), mapped to directions by GGX's own inversion (Walter et al. 2007, eq. 35):
//   cos^2(theta_h) = (1 - xi) / (1 + (alpha^2 - 1) xi),   phi = 2 pi u,
// under which D_GGX(h) (n.h) dw_h = dxi du. Each node then carries the weight
// 1 / (N M p(h)), p = D_GGX (n.h), so that sum(weight g(h)) -> integral of g dw_h. The
// mapping puts the nodes where the lobe is, so a narrow lobe needs no more of them; for
// D_GGX itself the integrand of the normalization is constant.
// The polar nodes are uniform in t with xi = 1 - (1 - t)^2 (weight x 2 (1 - t)): integrands
// that do not vanish with n.h at the horizon (the weak furnace's max(0, v.h)) are then
// bounded in t, where in xi they grow as 1 / sqrt(1 - xi) and the midpoint rule crawls.
#pragma once
#include <array>
#include <cmath>
#include <vector>

namespace brdfgen::conformance {

struct HalfVectorNode {
  std::array<double, 3> h;  // unit, about n = +z
  double weight;
};

inline double ggxDensity(double cosTheta, double alpha) {
  const double a2 = alpha * alpha, c2 = cosTheta * cosTheta;
  const double d = c2 * (a2 - 1) + 1;
  return a2 / (M_PI * d * d) * cosTheta;
}

inline std::vector<HalfVectorNode> ggxNodes(double alpha, int n, int m) {
  std::vector<HalfVectorNode> nodes;
  nodes.reserve(size_t(n) * m);
  const double a2 = alpha * alpha;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) / n, xi = 1 - (1 - t) * (1 - t);
    const double c = std::sqrt((1 - xi) / (1 + (a2 - 1) * xi)), s = std::sqrt(std::fmax(0.0, 1 - c * c));
    const double w = 2 * (1 - t) / (double(n) * m * ggxDensity(c, alpha));
    for (int j = 0; j < m; ++j) {
      const double phi = 2 * M_PI * (j + 0.5) / m;
      nodes.push_back({{s * std::cos(phi), s * std::sin(phi), c}, w});
    }
  }
  return nodes;
}

}  // namespace brdfgen::conformance
