// Direction helpers shared by the vector categories (double precision; the record
// stores the float rounding, which is what the device and the reference both see).
#pragma once
#include <cmath>
#include <cstdint>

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

// The local direction (z = up) with z = cosTheta exactly and azimuth phi.
inline Dir polar(double cosTheta, double phi) {
  const double s = std::sqrt(std::fmax(0.0, 1.0 - cosTheta * cosTheta));
  return {s * std::cos(phi), s * std::sin(phi), cosTheta};
}

// Rotates a local direction (z = up) into the frame of unit normal n [Duff et al. 2017]. Always
// inlined: random_batch.cpp's AVX-512 and AVX2 blocks compute it in their lanes, and an out-of-line
// copy emitted there could be the one every unit links to.
[[gnu::always_inline]] inline Dir aroundNormal(Dir n, Dir local) {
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

// A frame the edge categories build their directions in. An axis frame puts n on a
// coordinate axis (sign and axis from the seed) and permutes the local coordinates, so
// every dot product with n is one float component, exactly: n.v = 1e-7 means n.v = 1e-7f.
// A sphere frame puts n anywhere (dots with n are then rounded, ~2^-24).
struct Frame {
  bool axis = true;
  int k = 2;  // axis frames: n = sign e_k, local x -> e_(k+1), local y -> sign e_(k+2)
  double sign = 1;
  Dir n{0, 0, 1};  // sphere frames
};
inline Frame axisFrame(uint64_t seed, uint64_t index, uint64_t stream) {
  const uint64_t h = hash64(seed, index, stream);
  Frame f;
  f.k = static_cast<int>(h % 3);
  f.sign = (h >> 8) & 1 ? -1.0 : 1.0;
  return f;
}
inline Frame sphereFrame(uint64_t seed, uint64_t index, uint64_t stream) {
  Frame f;
  f.axis = false;
  f.n = uniformSphere(uniform01(seed, index, stream), uniform01(seed, index, stream + 1));
  return f;
}
inline Dir toWorld(const Frame& f, Dir local) {
  if (!f.axis) return aroundNormal(f.n, local);
  double w[3];
  w[f.k] = f.sign * local.z;
  w[(f.k + 1) % 3] = local.x;
  w[(f.k + 2) % 3] = f.sign * local.y;
  return {w[0], w[1], w[2]};
}
inline Dir normalOf(const Frame& f) { return toWorld(f, {0, 0, 1}); }

// albedo, f0 in [0, 1]^3 and metalness in [0, 1] from the seed (streams 40..46).
inline void randomMaterial(uint64_t seed, uint64_t index, BrdfInput& in) {
  for (int c = 0; c < 3; ++c) {
    in.albedo[c] = static_cast<float>(uniform01(seed, index, 40 + c));
    in.f0[c] = static_cast<float>(uniform01(seed, index, 43 + c));
  }
  in.metalness = static_cast<float>(uniform01(seed, index, 46));
}

BrdfInput makeRandom(uint64_t seed, uint64_t index);
BrdfInput makeWorkflow(uint64_t seed, uint64_t index);

// The edge categories (peak.cpp, geometry.cpp, extremes.cpp): each defines a fixed
// number of vectors; the seed varies what the category does not pin down (frames,
// azimuths, materials), never the property it stresses.
uint64_t roughnessZeroCount();
BrdfInput makeRoughnessZero(uint64_t seed, uint64_t index);
uint64_t alpha2UnderflowCount();
BrdfInput makeAlpha2Underflow(uint64_t seed, uint64_t index);
uint64_t cancellationCount();
BrdfInput makeCancellation(uint64_t seed, uint64_t index);
uint64_t grazingCount();
BrdfInput makeGrazing(uint64_t seed, uint64_t index);
uint64_t backfacingCount();
BrdfInput makeBackfacing(uint64_t seed, uint64_t index);
uint64_t unnormalizedCount();
BrdfInput makeUnnormalized(uint64_t seed, uint64_t index);
uint64_t oppositeCount();
BrdfInput makeOpposite(uint64_t seed, uint64_t index);
uint64_t mirrorCount();
BrdfInput makeMirror(uint64_t seed, uint64_t index);
uint64_t retroCount();
BrdfInput makeRetro(uint64_t seed, uint64_t index);
uint64_t fresnelEdgesCount();
BrdfInput makeFresnelEdges(uint64_t seed, uint64_t index);
uint64_t subnormalCount();
BrdfInput makeSubnormal(uint64_t seed, uint64_t index);
uint64_t hugeCount();
BrdfInput makeHuge(uint64_t seed, uint64_t index);

}  // namespace brdfgen::vectors
