// Physical properties measured on the device, from the emitted include itself (through
// the same check kernel the suite uses): the white furnace at alpha = 1, whose directional
// albedo has closed forms, and non-negativity over the hemisphere.
#include <gtest/gtest.h>

#include "conformance/tests/device_test.h"

#include <cmath>

#include "conformance/backends/select.h"
#include "conformance/check.h"
#include "gen/error.h"
#include "gen/presets.h"

namespace brdfgen {
namespace {

class PropertiesOnDevice : public testing::VulkanDeviceTest {
 protected:
  conformance::PathRun pathFor(const std::string& preset) {
    conformance::CheckRequest req;
    req.key = presetKey(preset);
    req.label = preset;
    return conformance::PathRun(req, *backend_);
  }
};

// E(mu) = integral over the hemisphere of f_r (n.l) dw_l with F = 1 (f0 = 1, metalness 1, no
// albedo), by the midpoint rule over (n.l, phi) on 2048 x 32 cells, each cell one device
// evaluation. At alpha = 1 (roughness 1, alpha = r^2) GGX's D is 1/pi and:
//   height-correlated Smith: E(mu) = 1 - mu ln(1 + 1/mu)
//   separable Smith:         E(mu) = 2 (1 - ln 2) / (1 + mu)
// Tolerance 1e-4 (the issue's): the midpoint rule's error is <= h^2/24 max|g''| with h = 1/2048
// and |g''| <= 2/mu^2 = 50 at mu = 0.2, i.e. < 5e-7; fp32 evaluation adds ~1e-6 relative per
// term, summed in double. Both are far below 1e-4, so a miss means the shader's G or D is wrong.
double furnaceOnDevice(conformance::PathRun& run, double mu) {
  constexpr int kMu = 2048, kPhi = 32;
  std::vector<vectors::BrdfInput> in(kMu * kPhi);
  const float v[3] = {static_cast<float>(std::sqrt(1 - mu * mu)), 0.0f, static_cast<float>(mu)};
  for (int i = 0; i < kMu; ++i)
    for (int j = 0; j < kPhi; ++j) {
      const double ml = (i + 0.5) / kMu, phi = 2 * M_PI * (j + 0.5) / kPhi, s = std::sqrt(1 - ml * ml);
      vectors::BrdfInput& r = in[i * kPhi + j];
      r = {};
      r.n[2] = 1;
      std::copy(v, v + 3, r.v);
      r.l[0] = static_cast<float>(s * std::cos(phi));
      r.l[1] = static_cast<float>(s * std::sin(phi));
      r.l[2] = static_cast<float>(ml);
      r.roughness = 1;
      r.metalness = 1;
      r.f0[0] = r.f0[1] = r.f0[2] = 1;
    }
  std::vector<uint8_t> category(in.size(), 0);
  std::vector<float> out(in.size() * 3);
  run.process(in, category, out);
  double sum = 0;
  for (size_t k = 0; k < in.size(); ++k) sum += out[k * 3];
  return sum * (1.0 / kMu) * (2 * M_PI / kPhi);
}

TEST_F(PropertiesOnDevice, WhiteFurnaceAtAlphaOneMatchesTheClosedForms) {
  auto correlated = pathFor("filament");  // g=smith-correlated, denom=visibility
  auto separable = pathFor("gltf");       // g=smith-separable, denom=visibility
  for (double mu : {0.2, 0.5, 0.9}) {
    const double m = static_cast<float>(mu);  // what the device sees
    EXPECT_NEAR(furnaceOnDevice(correlated, mu), 1 - m * std::log(1 + 1 / m), 1e-4) << "filament, mu " << mu;
    EXPECT_NEAR(furnaceOnDevice(separable, mu), 2 * (1 - std::log(2.0)) / (1 + m), 1e-4) << "gltf, mu " << mu;
  }
}

TEST_F(PropertiesOnDevice, TheLectureFailsTheFurnaceAnchorItDoesNotClaim) {
  // The lecture's Schlick-GGX G with 4 max(n.v, n.l) is not height-correlated Smith: the
  // anchor must not hold for it, or the test above could not tell variants apart.
  auto lecture = pathFor("lecture");
  const double m = static_cast<float>(0.2);
  EXPECT_GT(std::fabs(furnaceOnDevice(lecture, 0.2) - (1 - m * std::log(1 + 1 / m))), 1e-2);
}

TEST_F(PropertiesOnDevice, PhysicalPresetsAreNonNegativeOverTheHemisphere) {
  for (const char* preset : {"ue4", "filament", "filament-mobile", "gltf"}) {
    auto run = pathFor(preset);
    std::vector<vectors::BrdfInput> in(50000);
    for (size_t i = 0; i < in.size(); ++i) in[i] = vectors::findCategory("random").make(7, i);
    std::vector<uint8_t> category(in.size(), 0);
    std::vector<float> out(in.size() * 3);
    run.process(in, category, out);
    size_t negative = 0;
    for (float x : out) negative += x < 0;
    EXPECT_EQ(negative, 0u) << preset;
  }
}

}  // namespace
}  // namespace brdfgen
