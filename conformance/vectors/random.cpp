// The `random` category: n over the sphere, v and l stratified over n's hemisphere,
// roughness and metalness in [0, 1], albedo and f0 in [0, 1]^3.
#include <cmath>

#include "conformance/vectors/random_batch.h"
#include "conformance/vectors/sampling.h"

namespace brdfgen::vectors {

BrdfInput makeRandom(uint64_t seed, uint64_t i) {
  // 8 x 8 strata over each of v's and l's hemisphere parameterization, visited in turn.
  constexpr uint64_t kStrata = 8;
  const uint64_t sv = i % (kStrata * kStrata), sl = (i / (kStrata * kStrata)) % (kStrata * kStrata);
  auto stratum = [&](uint64_t s, uint64_t stream, int axis) {
    const uint64_t cell = axis == 0 ? s % kStrata : s / kStrata;
    return (static_cast<double>(cell) + uniform01(seed, i, stream)) / kStrata;
  };
  const Dir n = uniformSphere(uniform01(seed, i, 0), uniform01(seed, i, 1));
  const Dir v = aroundNormal(n, uniformHemisphere(stratum(sv, 2, 0), stratum(sv, 3, 1)));
  const Dir l = aroundNormal(n, uniformHemisphere(stratum(sl, 4, 0), stratum(sl, 5, 1)));
  BrdfInput in{};
  store(in.n, n);
  store(in.v, v);
  store(in.l, l);
  for (int c = 0; c < 3; ++c) {
    in.albedo[c] = static_cast<float>(uniform01(seed, i, 6 + c));
    in.f0[c] = static_cast<float>(uniform01(seed, i, 9 + c));
  }
  in.roughness = static_cast<float>(uniform01(seed, i, 12));
  in.metalness = static_cast<float>(uniform01(seed, i, 13));
  // Endpoints, each field on its own stream: a share of kEndpointShare at each end.
  // metalness: 1/8 exactly 0 and 1/8 exactly 1 (pure dielectric / pure metal);
  // roughness, albedo: 1/16 at 0 and 1/16 at 1; f0: 1/16 the dielectric 0.04 and 1/16
  // f0 = albedo (a metal's F0 is its base colour).
  auto end = [&](uint64_t stream, double share) {
    const double u = uniform01(seed, i, stream);
    return u < share ? 0 : u < 2 * share ? 1 : -1;
  };
  if (const int e = end(14, 1.0 / 8); e >= 0) in.metalness = static_cast<float>(e);
  if (const int e = end(15, 1.0 / 16); e >= 0) in.roughness = static_cast<float>(e);
  if (const int e = end(16, 1.0 / 16); e >= 0)
    for (float& a : in.albedo) a = static_cast<float>(e);
  if (const int e = end(17, 1.0 / 16); e >= 0)
    for (int c = 0; c < 3; ++c) in.f0[c] = e == 0 ? 0.04f : in.albedo[c];
  return in;
}

void applyWorkflow(BrdfInput& in) {
  for (int c = 0; c < 3; ++c)
    in.f0[c] = static_cast<float>(0.04 * (1.0 - in.metalness) + double(in.albedo[c]) * in.metalness);
}

BrdfInput makeWorkflow(uint64_t seed, uint64_t i) {
  BrdfInput in = makeRandom(seed ^ kWorkflowSeed, i);
  applyWorkflow(in);
  return in;
}

}  // namespace brdfgen::vectors
