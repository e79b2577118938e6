// The punctual lights (templates/lights, ref::Terms<real>): the formulas
// at their stiff points on the CPU, then the same points on lavapipe in both languages and
// precisions: a point light at distance 0 and at exactly its range, a spot exactly on its
// inner and outer edges, inner = outer. Nothing may come out NaN, and the device must agree
// with the interval model.
#include <gtest/gtest.h>

#include "conformance/tests/device_test.h"

#include <cmath>

#include "conformance/backends/select.h"
#include "conformance/kernel/scene_kernel.h"
#include "gen/scene.h"
#include "gen/specialize.h"
#include "gen/template_store.h"
#include "model/brdf_shade.h"
#include "model/error.h"
#include "model/interval.h"

namespace brdfgen {
namespace {

using ref::Interval16;
using ref::Interval32;
using ref::Vec3;

TEST(LightReference, DistanceFalloffAtItsStiffPoints) {
  EXPECT_DOUBLE_EQ(ref::Terms<double>{}.Falloff_Distance(0.0, 2.0), 1e4);  // d = 0: 1 / 1e-4, not 1 / 0
  EXPECT_DOUBLE_EQ(ref::Terms<double>{}.Falloff_Distance(4.0, 2.0), 0.0);  // d = range: the window closes
  EXPECT_DOUBLE_EQ(ref::Terms<double>{}.Falloff_Distance(9.0, 2.0), 0.0);  // beyond range
  EXPECT_NEAR(ref::Terms<double>{}.Falloff_Distance(1.0, 2.0), std::pow(1 - 1.0 / 16, 2),
              1e-15);  // (1 - (1/2)^4)^2 / 1
  // Inverse square well inside the range.
  EXPECT_NEAR(ref::Terms<double>{}.Falloff_Distance(0.01, 100.0) * 0.01, 1.0, 1e-11);
  for (double d2 : {0.0, 1e-8, 1e-4, 4.0}) {
    EXPECT_FALSE(ref::Terms<Interval32>{}.Falloff_Distance(Interval32(d2), Interval32(2.0)).nan) << d2;
    EXPECT_FALSE(ref::Terms<Interval16>{}.Falloff_Distance(Interval16(d2), Interval16(2.0)).nan) << d2;
  }
}

TEST(LightReference, SpotFalloffAtItsEdges) {
  EXPECT_DOUBLE_EQ(ref::Terms<double>{}.Falloff_Spot(0.75, 0.9, 0.75), 0.0);   // outer edge
  EXPECT_NEAR(ref::Terms<double>{}.Falloff_Spot(0.9, 0.9, 0.75), 1.0, 1e-15);  // inner edge
  EXPECT_DOUBLE_EQ(ref::Terms<double>{}.Falloff_Spot(0.5, 0.9, 0.75), 0.0);    // outside
  EXPECT_DOUBLE_EQ(ref::Terms<double>{}.Falloff_Spot(1.0, 0.9, 0.75), 1.0);    // inside
  // inner = outer: guarded like Filament, an edge 1/1024 wide in cosine, never 0 / 0.
  EXPECT_DOUBLE_EQ(ref::Terms<double>{}.Falloff_Spot(0.8, 0.8, 0.8), 0.0);
  EXPECT_NEAR(ref::Terms<double>{}.Falloff_Spot(0.8 + 1.0 / 2048, 0.8, 0.8), 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(ref::Terms<double>{}.Falloff_Spot(0.9, 0.8, 0.8), 1.0);
  for (double cd : {0.7, 0.8, 0.9})
    for (double inner : {0.8, 0.9}) {
      EXPECT_FALSE(ref::Terms<Interval32>{}.Falloff_Spot(Interval32(cd), Interval32(inner), Interval32(0.8)).nan);
      EXPECT_FALSE(ref::Terms<Interval16>{}.Falloff_Spot(Interval16(cd), Interval16(inner), Interval16(0.8)).nan);
    }
}

TEST(LightReference, PointLightAtTheSurfaceGivesAZeroLightVector) {
  Vec3<double> l;
  const auto radiance = ref::Terms<double>{}.Light_Point(Vec3<double>(0, 0, 0), Vec3<double>(1, 1, 1), 2.0, 3.0, l);
  EXPECT_EQ(l.x, 0.0);
  EXPECT_EQ(l.y, 0.0);
  EXPECT_EQ(l.z, 0.0);
  EXPECT_DOUBLE_EQ(radiance.x, 2e4);
  // A unit light vector everywhere else.
  ref::Terms<double>{}.Light_Point(Vec3<double>(0, 3, 4), Vec3<double>(1, 1, 1), 1.0, 10.0, l);
  EXPECT_NEAR(l.x * l.x + l.y * l.y + l.z * l.z, 1.0, 1e-15);
  const auto sun = ref::Terms<double>{}.Light_Directional(Vec3<double>(0, -1, 0), Vec3<double>(1, 0.5, 0.25), 4.0, l);
  EXPECT_EQ(l.y, 1.0);
  EXPECT_EQ(sun.y, 2.0);
}

TEST(LightTemplates, OnePerReferenceFunction) {
  for (const char* name : {"Falloff_Distance", "Falloff_Spot", "Light_Directional", "Light_Point", "Light_Spot"}) {
    const std::string text(templateText(std::string("lights/") + name + ".tmpl"));
    EXPECT_NE(text.find(std::string(" ") + name + "("), std::string::npos) << name;
    EXPECT_EQ(text.find(" if "), std::string::npos) << name << ": no data-dependent branches";
    EXPECT_EQ(text.find('?'), std::string::npos) << name << ": no data-dependent branches";
  }
}

// ---- on the device -------------------------------------------------------------------------
// A scene of one run-time light of each type; the records put the shading point at the origin
// facing +z, the viewer straight above.
const char* kStiffScene = R"(preset = "lecture"
[[lights]]
type = "directional"
[[lights]]
type = "point"
[[lights]]
type = "spot"
)";

struct Stiff {
  const char* what;
  conformance::LightValues directional, point, spot;
};

conformance::LightValues pointAt(std::array<double, 3> p, double range, double intensity = 1) {
  conformance::LightValues L;
  L.positionOrDirection = p;
  L.range = range;
  L.intensity = intensity;
  L.color = {1, 0.5, 0.25};
  return L;
}

conformance::LightValues spotAt(std::array<double, 3> p, double cosInner, double cosOuter) {
  conformance::LightValues L = pointAt(p, 20.0);
  L.direction = {0, 0, -1};
  L.cosInner = cosInner;
  L.cosOuter = cosOuter;
  return L;
}

std::vector<Stiff> stiffCases() {
  conformance::LightValues off;  // a directional light of zero intensity
  off.positionOrDirection = {0, 0, -1};
  off.intensity = 0;
  const auto dark = pointAt({0, 0, 5}, 1.0, 0.0);
  const auto darkSpot = spotAt({0, 0, 5}, 0.9, 0.8);
  // The spot at (3, 0, 4) above the shading point, pointing down: the point lies at cd = 0.8
  // in exact arithmetic (a 3-4-5 triangle).
  return {
      {"point light at distance 0", off, pointAt({0, 0, 0}, 2.0), darkSpot},
      {"point light exactly at its range", off, pointAt({0, 0, 2}, 2.0), darkSpot},
      {"point light just inside its range", off, pointAt({0, 0, 1.999}, 2.0), darkSpot},
      {"point light beyond its range", off, pointAt({0, 3, 4}, 2.0), darkSpot},
      {"spot: the point on the outer edge", off, dark, spotAt({3, 0, 4}, 0.9, 0.8)},
      {"spot: the point on the inner edge", off, dark, spotAt({3, 0, 4}, 0.8, 0.6)},
      {"spot: inner = outer, the point on the edge", off, dark, spotAt({3, 0, 4}, 0.8, 0.8)},
      {"spot: inner = outer = 1", off, dark, spotAt({0, 0, 4}, 1.0, 1.0)},
      {"spot at distance 0", off, dark, spotAt({0, 0, 0}, 0.9, 0.8)},
      {"directional light grazing",
       [] {
         conformance::LightValues L;
         L.positionOrDirection = {-1, 0, 0};
         L.intensity = 3;
         return L;
       }(),
       dark, darkSpot},
  };
}

class LightsOnDevice : public testing::VulkanDeviceTest {};

TEST_F(LightsOnDevice, StiffCasesAreFiniteAndWithinTheModel) {
  const Scene scene = parseScene(kStiffScene, "stiff.toml");
  const auto cases = stiffCases();
  for (Language lang : {Language::glsl, Language::hlsl})
    for (Precision p : {Precision::fp32, Precision::fp16}) {
      if (p == Precision::fp16 && !backend_->device().shaderFloat16) continue;
      const uint32_t S = conformance::sceneRecordFloats(scene);
      std::vector<float> records(cases.size() * S, 0.0f);
      for (size_t i = 0; i < cases.size(); ++i) {
        float* rec = &records[i * S];
        rec[2] = 1;                         // n = +z
        rec[3] = 0.6f, rec[5] = 0.8f;       // v
        rec[9] = rec[10] = rec[11] = 0.5f;  // albedo; position = origin
        rec[12] = 0.5f;                     // roughness
        rec[13] = 0.0f;                     // metalness
        rec[14] = rec[15] = rec[16] = 0.04f;
        conformance::setLight(scene, rec, 0, cases[i].directional);
        conformance::setLight(scene, rec, 1, cases[i].point);
        conformance::setLight(scene, rec, 2, cases[i].spot);
        if (p == Precision::fp16)
          for (int k : {3, 5, 12, 14, 15, 16})
            rec[k] = static_cast<float>(ref::roundNearest(rec[k], ref::Format::fp16));
      }
      for (bool specialize : {false, true}) {
        const SceneInclude inc = emitScene(scene, lang, p, specialize);
        const auto out = conformance::runScene(*backend_, scene, inc, records);
        for (size_t i = 0; i < cases.size(); ++i) {
          const auto j = conformance::judgeScene(scene, inc.key, p, &records[i * S], &out[i * 3]);
          const std::string where = std::string(cases[i].what) + " (" + std::string(name(lang)) + " " +
                                    std::string(name(p)) + (specialize ? ", specialized)" : ")");
          EXPECT_FALSE(j.deviceNonFinite)
              << where << ": " << out[i * 3] << " " << out[i * 3 + 1] << " " << out[i * 3 + 2];
          EXPECT_FALSE(j.modelNonFinite) << where;
          EXPECT_NE(j.verdict, conformance::Verdict::fail)
              << where << ": device " << out[i * 3] << ", model " << j.reference[0] << " in [" << j.lo[0] << ", "
              << j.hi[0] << "]";
        }
      }
    }
}

}  // namespace
}  // namespace brdfgen
