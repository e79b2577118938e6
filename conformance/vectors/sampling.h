// Direction helpers shared by the vector categories (double precision; the record
// stores the float rounding, which is what the device and the reference both see).
#pragma once
#include <cmath>

#include "conformance/vectors/vectors.h"

namespace brdfgen::vectors {

struct Dir {
  double x, y, z;
};

inline Dir normalized(Dir d) {
  const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  return {d.x / len, d.y / len, d.z / len};
}

inline Dir uniformSphere(double u1, double u2) {
  const double z = 1.0 - 2.0 * u1, r = std::sqrt(std::fmax(0.0, 1.0 - z * z));
  const double phi = 2.0 * M_PI * u2;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// Uniform over the +z hemisphere, in the normal's frame.
inline Dir uniformHemisphere(double u1, double u2) {
  const double z = u1, r = std::sqrt(std::fmax(0.0, 1.0 - z * z));
  const double phi = 2.0 * M_PI * u2;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

// Rotates a local direction (z = up) into the frame of unit normal n [Duff et al. 2017].
inline Dir aroundNormal(Dir n, Dir local) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z), b = n.x * n.y * a;
  const Dir t{1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x};
  const Dir bt{b, sign + n.y * n.y * a, -n.y};
  return {local.x * t.x + local.y * bt.x + local.z * n.x, local.x * t.y + local.y * bt.y + local.z * n.y,
          local.x * t.z + local.y * bt.z + local.z * n.z};
}

inline void store(float out[3], Dir d) {
  out[0] = static_cast<float>(d.x);
  out[1] = static_cast<float>(d.y);
  out[2] = static_cast<float>(d.z);
}

BrdfInput makeRandom(uint64_t seed, uint64_t index);

}  // namespace brdfgen::vectors
