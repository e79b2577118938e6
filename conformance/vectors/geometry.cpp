// Configurations of n, v, l: grazing, backfacing, opposite, mirror, retro. Materials
// come from the seed; the geometry is enumerated.
#include <array>
#include <cmath>

#include "conformance/vectors/sampling.h"

namespace brdfgen::vectors {
namespace {

double between(uint64_t seed, uint64_t index, uint64_t stream, double lo, double hi) {
  return lo + (hi - lo) * uniform01(seed, index, stream);
}

BrdfInput withMaterial(uint64_t seed, uint64_t index, double roughness) {
  BrdfInput in{};
  randomMaterial(seed, index, in);
  in.roughness = static_cast<float>(roughness);
  return in;
}

void place(BrdfInput& in, const Frame& f, Dir v, Dir l) {
  store(in.n, normalOf(f));
  store(in.v, toWorld(f, v));
  store(in.l, toWorld(f, l));
}

// ---- grazing ----------------------------------------------------------------------------
constexpr std::array kGrazing = {0.0, 1e-7, 1e-4, 1e-2};
constexpr std::array kModerate = {0.5, 1.0};
constexpr std::array kGrazingR = {0.1, 0.5, 1.0};
constexpr size_t kGrazingPairs = kGrazing.size() * kGrazing.size() + 2 * kGrazing.size() * kModerate.size();

std::array<double, 2> grazingPair(size_t p) {
  if (p < kGrazing.size() * kGrazing.size()) return {kGrazing[p / kGrazing.size()], kGrazing[p % kGrazing.size()]};
  p -= kGrazing.size() * kGrazing.size();
  const size_t half = kGrazing.size() * kModerate.size();
  if (p < half) return {kGrazing[p / kModerate.size()], kModerate[p % kModerate.size()]};
  p -= half;
  return {kModerate[p % kModerate.size()], kGrazing[p / kModerate.size()]};
}

// ---- backfacing -------------------------------------------------------------------------
constexpr std::array kBackNeg = {-1e-4, -0.01, -0.1, -0.5, -1.0};
constexpr std::array kBackPos = {0.1, 0.5, 0.9};
constexpr std::array kBothNeg = {-0.01, -0.5};
constexpr std::array kOverOne = {0x1p-23, 0x1p-20, 0x1p-16, 0x1p-10};  // |n.v| = 1 + this
constexpr size_t kBackfacingA = kBackNeg.size() * kBackPos.size();     // n.v < 0 < n.l, and swapped
constexpr size_t kBackfacingC = kBothNeg.size() * kBothNeg.size();     // both below
constexpr size_t kUnnormalized = 4 * kOverOne.size();                  // |n.v| or |n.l| > 1

// ---- opposite, mirror, retro --------------------------------------------------------------
constexpr std::array kOppositeExact = {1.0, 0.7, 0.3, 0.01, 0.0};
constexpr std::array kOppositeDelta = {0x1p-23, 0x1p-20, 0x1p-12, 1e-3, 0.1};
constexpr std::array kOppositeNear = {0.7, 0.2, 0.01};
constexpr std::array kMirrorNdotV = {1.0, 0.99, 0.9, 0.7, 0.5, 0.3, 0.1, 0.01};
constexpr std::array kMirrorR = {0.0, 0.01, 0.045, 0.1, 0.3, 0.6, 1.0};
constexpr std::array kRetroNdotV = {1.0, 0.9, 0.7, 0.5, 0.3, 0.1, 0.01, 1e-4, 0.0};
constexpr std::array kRetroR = {0.0, 0.045, 0.1, 0.3, 0.6, 1.0};

}  // namespace

uint64_t grazingCount() { return kGrazingPairs * kGrazingR.size(); }
BrdfInput makeGrazing(uint64_t seed, uint64_t i) {
  const auto [nv, nl] = grazingPair(i % kGrazingPairs);
  BrdfInput in = withMaterial(seed, i, kGrazingR[i / kGrazingPairs % kGrazingR.size()]);
  // l's azimuth is 0.3 pi .. 0.8 pi from v's: never opposite (that is `opposite`)
  const double psi = between(seed, i, 1, 0, 2 * M_PI), delta = between(seed, i, 2, 0.3 * M_PI, 0.8 * M_PI);
  place(in, axisFrame(seed, i, 3), polar(nv, psi), polar(nl, psi + delta));
  return in;
}

uint64_t backfacingCount() { return 2 * kBackfacingA + kBackfacingC; }
BrdfInput makeBackfacing(uint64_t seed, uint64_t i) {
  BrdfInput in = withMaterial(seed, i, between(seed, i, 4, 0.05, 1.0));
  const double psi = between(seed, i, 1, 0, 2 * M_PI), delta = between(seed, i, 2, 0.3 * M_PI, 0.8 * M_PI);
  const Frame f = axisFrame(seed, i, 3);
  uint64_t k = i % backfacingCount();
  if (k < 2 * kBackfacingA) {
    // a normal-mapped n tilted past v (or l): the raw dot is negative, the other positive
    const double neg = kBackNeg[k % kBackfacingA / kBackPos.size()], pos = kBackPos[k % kBackPos.size()];
    const bool viewBelow = k < kBackfacingA;
    place(in, f, polar(viewBelow ? neg : pos, psi), polar(viewBelow ? pos : neg, psi + delta));
    return in;
  }
  k -= 2 * kBackfacingA;
  place(in, f, polar(kBothNeg[k / kBothNeg.size()], psi), polar(kBothNeg[k % kBothNeg.size()], psi + delta));
  return in;
}

// Outside the contract (unit n, v, l): judged for robustness only (docs/tolerance.md, "Domain").
uint64_t unnormalizedCount() { return kUnnormalized; }
BrdfInput makeUnnormalized(uint64_t seed, uint64_t i) {
  BrdfInput in = withMaterial(seed, i, between(seed, i, 4, 0.05, 1.0));
  const double psi = between(seed, i, 1, 0, 2 * M_PI), delta = between(seed, i, 2, 0.3 * M_PI, 0.8 * M_PI);
  const Frame f = axisFrame(seed, i, 3);
  const uint64_t k = i % unnormalizedCount();
  // |n.v| (or n.l, or n itself) slightly above 1
  const double eps = kOverOne[k % kOverOne.size()], s = 1.0 + eps;
  const Dir up{0, 0, 1}, side = polar(0.6, psi + delta);
  switch (k / kOverOne.size()) {
    case 0: place(in, f, {0, 0, s}, side); break;   // v = (1 + eps) n
    case 1: place(in, f, {0, 0, -s}, side); break;  // v = -(1 + eps) n
    case 2: place(in, f, side, {0, 0, s}); break;   // l = (1 + eps) n
    default:                                        // n = (1 + eps) v, v = l
      place(in, f, up, up);
      store(in.n, toWorld(f, {0, 0, s}));
      break;
  }
  return in;
}

uint64_t oppositeCount() { return 2 * kOppositeExact.size() + kOppositeDelta.size() * kOppositeNear.size(); }
BrdfInput makeOpposite(uint64_t seed, uint64_t i) {
  BrdfInput in = withMaterial(seed, i, between(seed, i, 4, 0.0, 1.0));
  const double psi = between(seed, i, 1, 0, 2 * M_PI);
  uint64_t k = i % oppositeCount();
  if (k < 2 * kOppositeExact.size()) {
    // l = -v exactly (float negation is exact): v + l = 0, h = normalize(0)
    const Frame f = k % 2 ? sphereFrame(seed, i, 3) : axisFrame(seed, i, 3);
    const Dir v = toWorld(f, polar(kOppositeExact[k / 2], psi));
    store(in.n, normalOf(f));
    store(in.v, v);
    for (int c = 0; c < 3; ++c) in.l[c] = -in.v[c];
    return in;
  }
  k -= 2 * kOppositeExact.size();
  // nearly opposite: l = -v turned by delta, so |v + l| ~ delta
  const double delta = kOppositeDelta[k % kOppositeDelta.size()], nv = kOppositeNear[k / kOppositeDelta.size()];
  const Dir v = polar(nv, psi);
  const Dir w{-std::sin(psi), std::cos(psi), 0.0};  // unit, perpendicular to v
  const Dir l{-(std::cos(delta) * v.x + std::sin(delta) * w.x), -(std::cos(delta) * v.y + std::sin(delta) * w.y),
              -(std::cos(delta) * v.z + std::sin(delta) * w.z)};
  place(in, axisFrame(seed, i, 3), v, l);
  return in;
}

uint64_t mirrorCount() { return kMirrorNdotV.size() * kMirrorR.size() * 2; }
BrdfInput makeMirror(uint64_t seed, uint64_t i) {
  const size_t a = i % kMirrorNdotV.size(), r = i / kMirrorNdotV.size() % kMirrorR.size();
  const bool axis = (i / (kMirrorNdotV.size() * kMirrorR.size())) % 2 == 0;
  BrdfInput in = withMaterial(seed, i, kMirrorR[r]);
  const Dir v = polar(kMirrorNdotV[a], between(seed, i, 1, 0, 2 * M_PI));
  const Dir l{-v.x, -v.y, v.z};  // reflect(-v, n): h = n (exactly so in an axis frame)
  place(in, axis ? axisFrame(seed, i, 3) : sphereFrame(seed, i, 3), v, l);
  return in;
}

uint64_t retroCount() { return kRetroNdotV.size() * kRetroR.size(); }
BrdfInput makeRetro(uint64_t seed, uint64_t i) {
  const size_t a = i % kRetroNdotV.size(), r = i / kRetroNdotV.size() % kRetroR.size();
  BrdfInput in = withMaterial(seed, i, kRetroR[r]);
  const Frame f = (a + r) % 2 ? sphereFrame(seed, i, 3) : axisFrame(seed, i, 3);
  store(in.n, normalOf(f));
  store(in.v, toWorld(f, polar(kRetroNdotV[a], between(seed, i, 1, 0, 2 * M_PI))));
  for (int c = 0; c < 3; ++c) in.l[c] = in.v[c];  // l = v: h = v, v.h = 1
  return in;
}

}  // namespace brdfgen::vectors
