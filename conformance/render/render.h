// `brdfgen render`: pictures of an include drawn by the device (docs/pictures.md). The charts
// and lights (charts.cpp); the device work (device_pictures.cpp): sphere charts through the
// graphics path (backends/vulkan_graphics.h: the include #included in a fragment shader that
// intersects one analytic sphere per cell), the lobe plot and the check's error map through
// the check kernel (compute or fragment stage) judged with the check's tolerance model
// (conformance/judge/verdict.h); the layout on a canvas, labels and captions (canvas_layout.cpp).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/render/image.h"
#include "conformance/variant_under_test.h"
#include "gen/compiler.h"
#include "model/syntax.h"
#include "model/variant_key.h"

namespace brdfgen::render {

struct Material {
  std::string name;
  std::array<float, 3> albedo{0.5f, 0.5f, 0.5f};
  float roughness = 0.5f, metalness = 0.0f;
  std::array<float, 3> f0{0.04f, 0.04f, 0.04f};
};

// A light of `radiance` arriving from the unit direction `toLight` (camera space: x right,
// y up, z toward the viewer).
struct Light {
  std::array<float, 3> toLight{0, 0, 1};
  std::array<float, 3> radiance{1, 1, 1};
};
std::vector<Light> defaultLights();  // a key light from the upper left and a dim fill from the right

// cols x rows spheres, one material each (row-major), with labels.
struct SphereChart {
  std::string title;
  int cols = 0, rows = 0;
  std::vector<Material> cells;
  std::vector<std::string> colLabels, rowLabels;  // may be empty: each cell's name then
};
// Roughness across (cols values in [0.05, 1]), metalness down (rows values in [0, 1]);
// f0 = mix(0.04, albedo, metalness), the engine convention for a metalness workflow.
SphereChart roughnessMetalnessGrid(int cols = 6, int rows = 3, std::array<float, 3> albedo = {0.90f, 0.45f, 0.20f});
// The lecture's F0 chart: dielectrics (scalar F0) in the first row, metals (RGB F0) in the
// second, at one roughness (docs/pictures.md names the source table).
SphereChart f0Chart(float roughness = 0.3f);

// What a picture draws: the variant under test (its key is resolved for the precision by the
// functions below; its include emitted from the key when it has none of its own).
using conformance::VariantUnderTest;
// Its include's text: its own, or the one emitted from its key.
std::string includeOf(const VariantUnderTest& target);

struct Shaded {
  FloatImage radiance;       // linear, per pixel the sum over lights of brdf_direct * radiance
  FloatImage normal;         // the n the device passed to brdf_direct (after conversion to the precision)
  std::vector<uint8_t> hit;  // 1 where a sphere covers the pixel centre
};
// Draws the chart, `cell` pixels per sphere, through a fragment shader on `backend`
// (Vulkan). GLSL includes only (the sphere shader is GLSL); UserError otherwise.
Shaded shadeSpheres(backends::Backend& backend, const VariantUnderTest& target, const SphereChart& chart, int cell,
                    const std::vector<Light>& lights);

// The chart for display: tone-mapped spheres with the title, the labels and the caption
// lines (the tone mapping is always one of them).
Canvas layoutChart(const SphereChart& chart, const Shaded& shaded, int cell, const std::vector<std::string>& caption,
                   double exposure = 1.0);

// Per pixel max over channels of |a - b| / max(|a|, |b|) (0 where both are 0 or neither
// pixel is on a sphere; NaN where either is NaN or inf).
FloatImage relativeDifference(const Shaded& a, const Shaded& b);
// Two charts side by side and their difference as a heat map on a log scale
// (1e-4 .. 1) with a colour bar; NaN/inf pixels magenta.
Canvas layoutVersus(const SphereChart& chart, const Shaded& a, const Shaded& b, const FloatImage& diff, int cell,
                    const std::string& nameA, const std::string& nameB, const std::vector<std::string>& caption);

// f_r cos(theta_l) in the plane of incidence, for v at thetaV and l from -90 to +90
// degrees (samples of them), one curve per roughness, on the device (check kernel).
struct Lobes {
  double thetaVDegrees = 45;
  std::vector<float> roughnesses;
  std::vector<double> thetaL;             // radians, l = (sin, 0, cos)
  std::vector<std::vector<float>> value;  // [roughness][sample]: luminance of brdf_direct
  FloatImage asImage() const;             // rows = roughnesses, columns = samples (RGB = value)
};
Lobes computeLobes(backends::Backend& backend, const VariantUnderTest& target, Stage stage, const Material& material,
                   const std::vector<float>& roughnesses, double thetaVDegrees = 45, int samples = 361);
Canvas layoutLobes(const Lobes& lobes, const std::vector<std::string>& caption, int size = 320);

// The check's error over (theta_v across, theta_l down), both 0..90 degrees, v and l on
// opposite sides of n in the plane of incidence, for one material: per vector the device's
// distance from the model in units of the tolerance on that side (<= 1 inside the
// interval), its verdict, and whether the device or the spec is non-finite/unbounded.
struct ErrorMap {
  int size = 0;
  std::vector<float> units;      // size x size, row-major (theta_l rows)
  std::vector<uint8_t> verdict;  // conformance::Verdict
  std::vector<uint8_t> nonFinite, unbounded;
  uint64_t pass = 0, warn = 0, fail = 0;
  FloatImage asImage() const;  // RGB = units (NaN where the device is non-finite)
};
ErrorMap computeErrorMap(backends::Backend& backend, const VariantUnderTest& target, Stage stage,
                         const Material& material, int size = 64);
Canvas layoutErrorMap(const ErrorMap& map, const std::vector<std::string>& caption, int scale = 4);

}  // namespace brdfgen::render
