// Extreme values: fresnel-edges (f0 at 0 and 1, v.h at its ends), subnormal inputs,
// huge (HDR) albedo and f0.
#include <array>
#include <cmath>
#include <limits>

#include "conformance/vectors/sampling.h"

namespace brdfgen::vectors {
namespace {

double between(uint64_t seed, uint64_t index, uint64_t stream, double lo, double hi) {
  return lo + (hi - lo) * uniform01(seed, index, stream);
}

void place(BrdfInput& in, const Frame& f, Dir v, Dir l) {
  store(in.n, normalOf(f));
  store(in.v, toWorld(f, v));
  store(in.l, toWorld(f, l));
}

void fill3(float out[3], double a, double b, double c) {
  out[0] = static_cast<float>(a);
  out[1] = static_cast<float>(b);
  out[2] = static_cast<float>(c);
}

// ---- fresnel-edges ------------------------------------------------------------------------
constexpr std::array<std::array<double, 3>, 3> kEdgeF0 = {{{0, 0, 0}, {1, 1, 1}, {0, 0.5, 1}}};
constexpr std::array kEdgeVdotH = {1e-7, 1e-4, 1e-2, 0.1};  // v.h -> 0: v and l nearly opposite
constexpr std::array kEdgeTilt = {0.0, M_PI / 3};           // angle between n and h
constexpr size_t kEdgeLow = kEdgeVdotH.size() * kEdgeTilt.size();
constexpr size_t kEdgeGeometries = kEdgeLow + 3 + 2 + 1 + 1;

// ---- subnormal ------------------------------------------------------------------------------
constexpr size_t kSubnormalCases = 20;

// ---- huge -----------------------------------------------------------------------------------
constexpr std::array kHuge = {1e4, 65504.0, 65520.0, 1e5, 1e10, 1e20, 1e30, 0x1.fffffep127};

}  // namespace

uint64_t fresnelEdgesCount() { return kEdgeF0.size() * kEdgeGeometries; }
BrdfInput makeFresnelEdges(uint64_t seed, uint64_t i) {
  BrdfInput in{};
  randomMaterial(seed, i, in);
  in.roughness = static_cast<float>(between(seed, i, 4, 0.05, 1.0));
  const auto& f0 = kEdgeF0[i / kEdgeGeometries % kEdgeF0.size()];
  fill3(in.f0, f0[0], f0[1], f0[2]);
  const Frame f = axisFrame(seed, i, 3);
  const double psi = between(seed, i, 1, 0, 2 * M_PI);
  size_t g = i % kEdgeGeometries;
  if (g < kEdgeLow) {
    // h on the frame's axis, v and l mirror images across it (float negation is exact), so
    // v + l = (0, 0, 2 v.h) exactly and v.h is the float of the target; n is h tilted
    // sideways (perpendicular to the v-l plane), so n.v = n.l = v.h cos(tilt), n.h = cos(tilt)
    const double vh = kEdgeVdotH[g % kEdgeVdotH.size()], tilt = kEdgeTilt[g / kEdgeVdotH.size()];
    const Dir v = polar(vh, psi);
    place(in, f, v, {-v.x, -v.y, v.z});
    store(in.n, toWorld(f, {-std::sin(tilt) * std::sin(psi), std::sin(tilt) * std::cos(psi), std::cos(tilt)}));
    return in;
  }
  g -= kEdgeLow;
  const Dir v = polar(0.6, psi);
  place(in, f, v, v);
  if (g < 3) {
    // v = l, both (1 + k 2^-23) long: v.h = |v| > 1 in exact arithmetic (saturate's job)
    const double s = 1.0 + static_cast<double>(1 << g) * 0x1p-23;
    store(in.v, toWorld(f, {v.x * s, v.y * s, v.z * s}));
    store(in.l, toWorld(f, {v.x * s, v.y * s, v.z * s}));
    return in;
  }
  g -= 3;
  if (g < 2) {
    // l one or two float steps from v: v.h rounds to 1 or just above
    for (uint64_t k = 0; k <= g; ++k) in.l[0] = std::nextafter(in.l[0], 2.0f);
    return in;
  }
  g -= 2;
  if (g == 0) return in;  // v = l exactly: v.h = |v| = 1 +- 2^-24
  // v.h = 0.5, n = h: the middle, for comparison
  const Dir u{-std::sin(psi), std::cos(psi), 0.0};
  const double s = std::sqrt(0.75);
  place(in, f, {s * u.x, s * u.y, 0.5}, {-s * u.x, -s * u.y, 0.5});
  return in;
}

uint64_t subnormalCount() { return kSubnormalCases; }
BrdfInput makeSubnormal(uint64_t seed, uint64_t i) {
  BrdfInput in{};
  const double psi = between(seed, i, 1, 0, 2 * M_PI);
  const Frame f = axisFrame(seed, i, 3);
  Dir v = polar(0.6, psi), l = polar(0.8, psi + 2.0);
  fill3(in.albedo, 0.5, 0.5, 0.5);
  fill3(in.f0, 0.04, 0.04, 0.04);
  in.roughness = 0.5f;
  in.metalness = 0.3f;
  const double tiny = 0x1p-149, sub = 0x1p-140, big = 0x1.fffffcp-127;  // fp32 subnormals
  bool custom = false;
  switch (i % kSubnormalCases) {
    case 0: in.roughness = static_cast<float>(tiny); break;
    case 1: in.roughness = static_cast<float>(sub); break;
    case 2: in.roughness = static_cast<float>(0x1p-127); break;
    case 3: in.roughness = static_cast<float>(big); break;
    case 4: in.metalness = static_cast<float>(tiny); break;
    case 5: in.metalness = static_cast<float>(0x1p-130); break;
    case 6: fill3(in.albedo, tiny, tiny, tiny); break;
    case 7: fill3(in.albedo, 0x1p-133, 0x1p-133, 0x1p-133); break;
    case 8: fill3(in.albedo, sub, 0.5, 1.0); break;
    case 9: fill3(in.f0, tiny, tiny, tiny); break;
    case 10: fill3(in.f0, 0x1p-130, 0x1p-130, 0x1p-130); break;
    case 11: fill3(in.f0, sub, 0.5, 1.0); break;
    case 12:  // n = an axis plus subnormal components
      place(in, f, v, l);
      store(in.n, toWorld(f, {tiny, sub, 1.0}));
      custom = true;
      break;
    case 13:  // subnormal direction components
      v = {std::sqrt(0.64), 0x1p-135, 0.6};
      l = {-std::sqrt(0.36), -tiny, 0.8};
      break;
    case 14: v = {1.0, 0.0, sub}; break;  // n.v subnormal
    case 15:                              // n.v and n.l subnormal: 4 max(n.v, n.l) may flush to 0
      v = {std::cos(psi), std::sin(psi), tiny};
      l = {-std::sin(psi), std::cos(psi), 0x1p-130};
      break;
    case 16:  // n.h = 1 (mirror) with a subnormal roughness: a2 is the clamp
      in.roughness = static_cast<float>(tiny);
      l = {-v.x, -v.y, v.z};
      break;
    case 17:  // every material input subnormal
      in.roughness = in.metalness = static_cast<float>(tiny);
      fill3(in.albedo, tiny, tiny, tiny);
      fill3(in.f0, tiny, tiny, tiny);
      break;
    case 18:  // F = f0 (v = l) with a subnormal f0
      fill3(in.f0, tiny, sub, big);
      l = v;
      break;
    default:  // v = l = n with a subnormal roughness
      in.roughness = static_cast<float>(tiny);
      v = l = {0, 0, 1};
      break;
  }
  if (!custom) place(in, f, v, l);
  return in;
}

uint64_t hugeCount() { return kHuge.size() * 2 * 2; }
BrdfInput makeHuge(uint64_t seed, uint64_t i) {
  BrdfInput in{};
  randomMaterial(seed, i, in);
  const double a = kHuge[i % kHuge.size()];
  const bool hugeF0 = (i / kHuge.size()) % 2 == 1, mirror = (i / (2 * kHuge.size())) % 2 == 1;
  for (int c = 0; c < 3; ++c) in.albedo[c] = static_cast<float>(a * (1.0 - 0.25 * c));
  if (hugeF0) fill3(in.f0, a, a * 0.5, a * 0.25);
  in.metalness = i % 2 ? 0.5f : 0.0f;
  const double psi = between(seed, i, 1, 0, 2 * M_PI);
  if (mirror) {
    // n.h = 1 with a small roughness: D ~ 1 / (pi a2) is large too
    in.roughness = 0.05f;
    const Dir v = polar(0.7, psi);
    place(in, axisFrame(seed, i, 3), v, {-v.x, -v.y, v.z});
  } else {
    in.roughness = static_cast<float>(between(seed, i, 4, 0.05, 1.0));
    place(in, sphereFrame(seed, i, 3), uniformHemisphere(between(seed, i, 5, 0.05, 1.0), uniform01(seed, i, 6)),
          uniformHemisphere(between(seed, i, 7, 0.05, 1.0), uniform01(seed, i, 8)));
  }
  return in;
}

}  // namespace brdfgen::vectors
