// `compare`: the ground truth against its papers' closed forms, the model-error and findings
// bookkeeping, the reports, and the CLI's bad input. Device parts skip without Vulkan.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <regex>

#include <nlohmann/json.hpp>

#include "conformance/backends/vulkan_backend.h"
#include "conformance/compare/compare.h"
#include "conformance/compare/ground_truth.h"
#include "conformance/compare/model_error.h"
#include "conformance/compare/report.h"
#include "conformance/tests/cli_runner.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen::compare {
namespace {

namespace fs = std::filesystem;
using gt::Real;

constexpr double kPi = 3.14159265358979323846;

// ---- Ground truth --------------------------------------------------------------------------

TEST(GroundTruth, GgxAtAlphaOneIsOneOverPi) {
  for (Real c : {0.05L, 0.3L, 0.5L, 0.8L, 1.0L}) EXPECT_NEAR(double(gt::D(c, 1)), 1 / kPi, 1e-15) << double(c);
}

TEST(GroundTruth, GgxIsNormalizedOverProjectedArea) {
  // integral of D(h) cos(theta_h) d(omega_h) = 1 [Walter et al. 2007]; midpoint rule in theta
  for (Real alpha : {0.2L, 0.5L, 1.0L}) {
    const int steps = 200000;
    Real sum = 0;
    for (int i = 0; i < steps; ++i) {
      const Real theta = (i + 0.5L) / steps * (gt::kPi / 2);
      sum += gt::D(std::cos(theta), alpha) * std::cos(theta) * std::sin(theta);
    }
    EXPECT_NEAR(double(sum * 2 * gt::kPi * (gt::kPi / 2) / steps), 1.0, 1e-6) << double(alpha);
  }
}

TEST(GroundTruth, SmithClosedForms) {
  // Lambda(60 deg, alpha = 1) = (-1 + sqrt(1 + tan^2 60)) / 2 = (-1 + 2) / 2
  EXPECT_NEAR(double(gt::Lambda(0.5L, 1)), 0.5, 1e-15);
  EXPECT_NEAR(double(gt::G1(0.5L, 1)), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(double(gt::G2(0.5L, 0.5L, 1)), 0.5, 1e-15);
  EXPECT_EQ(double(gt::G2(1, 1, 0.7L)), 1.0);  // no masking at normal incidence
  for (Real nv : {0.05L, 0.3L, 0.9L})
    for (Real nl : {0.1L, 0.6L, 1.0L})
      for (Real a : {0.01L, 0.25L, 1.0L}) {
        // G1 = 2 / (1 + sqrt(1 + alpha^2 tan^2))  [Walter et al. 2007, eq. 34]
        const Real tan2 = (1 - nv * nv) / (nv * nv);
        EXPECT_NEAR(double(gt::G1(nv, a)), double(2 / (1 + std::sqrt(1 + a * a * tan2))), 1e-15);
        // The height-correlated G2 / (4 n.v n.l) is the visibility engines write as
        // 0.5 / (n.l sqrt(n.v^2 (1 - a^2) + a^2) + n.v sqrt(n.l^2 (1 - a^2) + a^2))
        const Real a2 = a * a;
        const Real V = 0.5L / (nl * std::sqrt(nv * nv * (1 - a2) + a2) + nv * std::sqrt(nl * nl * (1 - a2) + a2));
        EXPECT_NEAR(double(gt::G2(nv, nl, a) / (4 * nv * nl) / V), 1.0, 1e-15);
      }
}

TEST(GroundTruth, FresnelReproducesF0AtNormalIncidence) {
  for (Real f0 : {0.0L, 0.02L, 0.04L, 0.25L, 0.5L, 0.9L, 0.999L}) {
    EXPECT_NEAR(double(gt::FrDielectric(1, gt::etaFromF0(f0))), double(f0), 1e-15) << double(f0);
    for (Real g : {0.0L, 0.3L, 1.0L})
      EXPECT_NEAR(double(gt::FrComplex(1, gt::gulbrandsenEta(f0, g))), double(f0), 1e-14)
          << double(f0) << " g " << double(g);
    for (Real m : {0.0L, 0.5L, 1.0L}) EXPECT_NEAR(double(gt::F(1, f0, m)), double(f0), 1e-14);
  }
  // Gulbrandsen's g = 0 end is the dielectric through r (k = 0); both go to 1 at grazing.
  EXPECT_NEAR(double(gt::gulbrandsenEta(0.04L, 0).imag()), 0.0, 1e-9);
  EXPECT_NEAR(double(gt::gulbrandsenEta(0.04L, 0).real()), 1.5, 1e-15);
  EXPECT_NEAR(double(gt::FrDielectric(0, 1.5L)), 1.0, 1e-15);
  EXPECT_NEAR(double(gt::FrComplex(0, gt::gulbrandsenEta(0.9L, 1))), 1.0, 1e-15);
  // Glass (n = 1.5) at 45 degrees: Rs = 0.0920, Rp = 0.0085, unpolarized 0.0502 (Hecht, Optics, 4.6)
  EXPECT_NEAR(double(gt::FrDielectric(std::sqrt(0.5L), 1.5L)), 0.05024, 1e-5);
}

TEST(GroundTruth, ZeroBelowTheHorizonAndUnclampedAlpha) {
  vectors::BrdfInput in{{0, 0, 1}, {0.6f, 0, 0.8f}, {-0.6f, 0, -0.8f}, {1, 1, 1}, 0.5f, 0.0f, {0.04f, 0.04f, 0.04f}};
  EXPECT_EQ(double(gt::evaluate(in).total()[0]), 0.0);
  // roughness 0 off the mirror direction: a delta's value there is 0, not a clamp's
  in = {{0, 0, 1}, {0.6f, 0, 0.8f}, {0, 0.6f, 0.8f}, {0, 0, 0}, 0.0f, 1.0f, {1, 1, 1}};
  EXPECT_EQ(double(gt::evaluate(in).specular[0]), 0.0);
}

// ---- Model error and findings -----------------------------------------------------------------

// The ground truth's formulas written again, in double, in other algebraic forms (D with
// (a2 - 1) cos^2 + 1, the visibility form of G2, Fresnel through s- and p-amplitudes of
// std::complex<double>, Gulbrandsen's g = 1 in closed form): the model error against the
// long double ground truth is ~0 — up to ~1e-7 where (a2 - 1) cos^2 + 1 cancels in double
// near D's peak at small alpha.
RGB groundTruthInDouble(const vectors::BrdfInput& in) {
  auto dot3 = [](const float* a, const float* b) {
    return double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
  };
  const double nv = dot3(in.n, in.v), nl = dot3(in.n, in.l);
  if (!(nv > 0 && nl > 0)) return {0, 0, 0};
  double h[3];
  for (int c = 0; c < 3; ++c) h[c] = double(in.v[c]) + in.l[c];
  const double len = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  double nh = 0, vh = 0;
  for (int c = 0; c < 3; ++c) {
    nh += in.n[c] * h[c] / len;
    vh += in.v[c] * h[c] / len;
  }
  const double a2 = std::pow(double(in.roughness), 4), m = in.metalness;
  const double d = nh * nh * (a2 - 1) + 1, D = a2 / (kPi * d * d);
  const double V = 0.5 / (nl * std::sqrt(nv * nv * (1 - a2) + a2) + nv * std::sqrt(nl * nl * (1 - a2) + a2));
  auto fresnel = [&](std::complex<double> eta) {
    const std::complex<double> ct = std::sqrt(1.0 - (1 - vh * vh) / (eta * eta));
    const auto rs = (vh - eta * ct) / (vh + eta * ct), rp = (eta * vh - ct) / (eta * vh + ct);
    return (std::norm(rs) + std::norm(rp)) / 2;
  };
  RGB out;
  for (int c = 0; c < 3; ++c) {
    const double f0 = std::min(double(in.f0[c]), 1 - 1e-9);  // as the ground truth clamps it
    const double s = std::sqrt(f0);
    const double n = (1 - f0) / (1 + f0);  // Gulbrandsen with g = 1
    const double k = 2 * s / (1 + f0);
    const double F = (1 - m) * fresnel((1 + s) / (1 - s)) + m * fresnel({n, k});
    out[c] = D * V * F * nl + in.albedo[c] / kPi * (1 - F) * (1 - m) * nl;
  }
  return out;
}

const AlbedoTable& albedoTable() {
  static const AlbedoTable table;  // the ground truth's quadrature: a few seconds, built once
  return table;
}

vectors::Selection randomOnly(uint64_t count) {
  vectors::Selection s;
  s.categories = {vectors::categoryIndex("random")};
  s.randomCount = count;
  return s;
}

TEST(ModelError, TheGroundTruthsOwnFormulasHaveNone) {
  const TruthTable truth(randomOnly(3000), ref::Format::fp32);
  const ModelError e = measureModelError(groundTruthInDouble, truth);
  ASSERT_EQ(e.total.size(), 3u);  // random, random-workflow, all
  EXPECT_EQ(e.total[1].category, kWorkflow);
  EXPECT_EQ(e.totalAll().vectors, 3000u);
  EXPECT_EQ(e.totalAll().nonFinite, 0u);
  EXPECT_LT(e.totalAll().max, 1e-6);
  EXPECT_LT(e.specularAll().max, 1e-6);
  EXPECT_LT(e.totalAll().mean, 1e-9);
  const Findings f = findingsOf(groundTruthInDouble);
  EXPECT_NEAR(f.diffuseScale, 1.0, 1e-6);
  EXPECT_NEAR(f.specularScale, 1.0, 1e-6);
  EXPECT_NEAR(f.specularReciprocity, 1.0, 1e-6);
  EXPECT_TRUE(f.notes.empty()) << f.notes.front();
  for (const AlbedoError& a : measureAlbedo(groundTruthInDouble, albedoTable())) EXPECT_LT(a.maxAbs, 1e-6) << a.setup;
}

TEST(ModelError, FurnaceAlbedoOfTheGroundTruth) {
  // Single scattering loses energy with roughness, never gains it; smooth is nearly white.
  const auto albedo = measureAlbedo(groundTruthInDouble, albedoTable());
  const AlbedoError& furnace = albedo.front();
  ASSERT_EQ(furnace.setup, "furnace");
  double smooth = 0, rough = 0;
  for (const auto& p : furnace.points) {
    if (p.cosTheta_v != 1.0) continue;
    if (p.roughness == 0.25) smooth = p.truth;
    if (p.roughness == 1.0) rough = p.truth;
  }
  EXPECT_GT(smooth, 0.98);
  EXPECT_LT(smooth, 1.0 + 1e-3);
  for (const auto& p : furnace.points) EXPECT_LE(p.truth, 1.0 + 1e-3) << p.roughness << " " << p.cosTheta_v;
  // alpha = 1 at normal incidence in closed form: D = 1/pi, G2 = 2 cos / (1 + cos), so
  // E = 1/(4 pi) * 2 pi * integral of 2c/(1+c) dc = 1 - ln 2
  for (const auto& p : furnace.points) {
    if (p.roughness == 1.0 && p.cosTheta_v == 1.0) {
      EXPECT_NEAR(p.truth, 1 - std::log(2.0), 1e-7);  // the nodes' directions are stored as float
    }
  }
  EXPECT_LT(rough, smooth - 0.1);  // GGX at alpha = 1 loses tens of percent [Kulla and Conty 2017]
  // The quadrature against a brute-force uniform grid over the hemisphere (roughness 0.5, n.v = 0.5)
  const double mu = 0.5;
  double brute = 0;
  const int nt = 1200, np = 600;
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < np; ++j) {
      const double ct = (i + 0.5) / nt, st = std::sqrt(1 - ct * ct), phi = 2 * kPi * (j + 0.5) / np;
      vectors::BrdfInput in{{0, 0, 1},
                            {float(std::sqrt(1 - mu * mu)), 0, float(mu)},
                            {float(st * std::cos(phi)), float(st * std::sin(phi)), float(ct)},
                            {0, 0, 0},
                            0.5f,
                            1.0f,
                            {1, 1, 1}};
      brute += double(gt::evaluate(in).specular[1]) * (2 * kPi / (double(nt) * np));  // d(omega) = d(cos) d(phi)
    }
  for (const auto& p : furnace.points) {
    if (p.roughness == 0.5 && std::fabs(p.cosTheta_v - mu) < 1e-12) {
      EXPECT_NEAR(p.truth, brute, 2e-3);
    }
  }
}

TEST(ModelError, LectureHasModelErrorAndItsLightUnitFinding) {
  const VariantKey key = presetKey("lecture");
  const Model model = referenceModel(key);
  const Findings f = findingsOf(model, &key);
  EXPECT_NEAR(f.diffuseScale, kPi, 1e-5);  // Lambert without 1/pi
  EXPECT_NEAR(f.specularScale, 1.0, 1e-5);
  EXPECT_NEAR(f.specularReciprocity, 0.25 / 0.9, 1e-4);  // 4 max(n.v, n.l) is symmetric in v and l
  EXPECT_NE(f.units.find("no 1/pi"), std::string::npos) << f.units;
  bool denomNote = false;
  for (const auto& n : f.notes) denomNote |= n.find("4 max(n.v, n.l)") != std::string::npos;
  EXPECT_TRUE(denomNote);

  const TruthTable truth(randomOnly(2000), ref::Format::fp32);
  const ModelError e = measureModelError(model, truth);
  EXPECT_GT(e.totalAll().mean, 0.1);      // the pi on the diffuse is not folded away
  EXPECT_GT(e.specularAll().mean, 1e-3);  // Schlick-GGX, Schlick, max(): a different specular too
  EXPECT_GT(e.totalAll().p99, e.totalAll().mean);
  EXPECT_GE(e.totalAll().max, e.totalAll().p99);
}

TEST(ModelError, EveryPresetStatesItsLightUnits) {
  for (const Preset& p : presets()) {
    const VariantKey key = presetKey(p.name);
    const Findings f = findingsOf(referenceModel(key), &key);
    EXPECT_FALSE(f.units.empty()) << p.name;
    EXPECT_TRUE(std::isfinite(f.diffuseScale) || key.is(Axis::diffuse, "none")) << p.name;
  }
}

TEST(ModelError, NonFiniteAndNegativeAreCountedNotAveraged) {
  const TruthTable truth(randomOnly(100), ref::Format::fp32);
  const ModelError e = measureModelError(
      [](const vectors::BrdfInput& in) -> RGB {
        if (in.roughness < 0.5f) return {std::nan(""), 0, 0};
        return {-1, -1, -1};
      },
      truth);
  const ErrorStats& s = e.totalAll();
  EXPECT_EQ(s.nonFinite + s.measured, 100u);
  EXPECT_GT(s.nonFinite, 0u);
  EXPECT_EQ(s.negative, s.measured);
  EXPECT_TRUE(std::isfinite(s.mean));
}

// ---- Variant lists, Pareto front ------------------------------------------------------------------

TEST(Compare, VariantsListReadsNamesKeysAndComments) {
  const std::string lecture(presetKey("lecture").str());
  const auto v = parseVariantsList("# presets\n  lecture   # the lecture\n\n" + lecture + "\n", "list.txt");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].label, "lecture");
  EXPECT_EQ(v[1].label, "lecture");  // a key equal to a preset's is named after it
  EXPECT_EQ(uniqueVariants(v).size(), 1u);
}

TEST(Compare, BadVariantsFileIsAUserError) {
  auto message = [](const std::string& text) {
    try {
      parseVariantsList(text, "bad.txt");
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("lecture\nno-such-preset\n").find("bad.txt:2: unknown preset 'no-such-preset'"), std::string::npos);
  EXPECT_NE(message("ndf=nope\n").find("bad.txt:1:"), std::string::npos);
  EXPECT_NE(message("# only comments\n\n").find("no variants"), std::string::npos);
  EXPECT_THROW(readVariantsFile("/no/such/file.txt"), UserError);
}

TEST(Compare, ParetoFront) {
  // (time, error): 0 and 2 are on the front; 1 is beaten by 0 on both; 3 ties 2's time, worse error
  const auto front = paretoFront({{1.0, 0.1}, {1.2, 0.2}, {1.5, 0.01}, {1.5, 0.02}, {2.0, 0.01}});
  EXPECT_EQ(front, (std::vector<size_t>{0, 2}));
}

TEST(CompareCli, BadVariantsFileExitsTwoAndWritesNothing) {
  const fs::path dir = fs::temp_directory_path() / ("brdfgen-compare-bad-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  { std::ofstream(dir / "list.txt") << "lecture\nnot-a-preset # typo\n"; }
  const auto r =
      testing::runCli("compare --variants " + (dir / "list.txt").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(testing::lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("list.txt:2: unknown preset 'not-a-preset'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// ---- The whole run (device) ----------------------------------------------------------------------

std::unique_ptr<backends::Backend> vulkanOrNull(std::string* why) {
  try {
    return backends::openVulkan("");
  } catch (const std::exception& e) {
    *why = e.what();
    return nullptr;
  }
}

TEST(CompareRun, WritesAllFourReportsForTwoPresets) {
  std::string why;
  auto backend = vulkanOrNull(&why);
  if (!backend) GTEST_SKIP() << "no Vulkan device: " << why;
  CompareRequest req;
  for (const Preset& p : presets())
    if (req.variants.size() < 2) req.variants.push_back(variantOf(presetKey(p.name), ""));
  req.selection.randomCount = 300;
  req.rounds = 2;
  req.repeats = 2;
  req.invocations = 512;
  req.compileRepeats = 1;
  const CompareResult r = runCompare(req, *backend);
  ASSERT_EQ(r.variants.size(), req.variants.size());
  EXPECT_EQ(r.variants[r.baseline].timing.relative, 1.0);
  for (const auto& v : r.variants) {
    EXPECT_GT(v.timing.medianNs, 0) << v.variant.label;
    EXPECT_EQ(v.timing.samples.size(), 4u);
    EXPECT_GT(v.cost.counts.total, 0);
    ASSERT_TRUE(v.implementation.has_value());
    EXPECT_EQ(v.model.total.size(), req.selection.categories.size() + 2);  // + random-workflow, all
    ASSERT_FALSE(v.properties.empty()) << v.variant.label;
    for (const auto& row : v.properties) EXPECT_FALSE(row.failsClaim()) << v.variant.label << " " << row.property;
  }

  const fs::path dir = fs::temp_directory_path() / ("brdfgen-compare-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  writeReports(r, (dir / "nested").string(), "test");
  for (const char* f : kReportFiles) EXPECT_TRUE(fs::exists(dir / "nested" / f)) << f;
  const std::string svg = testing::slurp((dir / "nested" / "error-vs-time.svg").string());
  const std::regex circle("<circle class=\"variant");
  EXPECT_EQ(std::distance(std::sregex_iterator(svg.begin(), svg.end(), circle), std::sregex_iterator()),
            static_cast<std::ptrdiff_t>(r.variants.size()));
  EXPECT_NE(svg.find("<polyline class=\"pareto\""), std::string::npos);
  EXPECT_NE(svg.find("Pareto front"), std::string::npos);
  for (const auto& v : r.variants) EXPECT_NE(svg.find(">" + v.variant.label + "<"), std::string::npos);
  const auto json = nlohmann::json::parse(testing::slurp((dir / "nested" / "report.json").string()));
  EXPECT_EQ(json["variants"].size(), r.variants.size());
  EXPECT_EQ(json["device"]["name"], r.device.name);
  EXPECT_EQ(testing::lineCount(testing::slurp((dir / "nested" / "report.csv").string())),
            static_cast<int>(r.variants.size()) + 1);
  const std::string md = testing::slurp((dir / "nested" / "report.md").string());
  EXPECT_NE(md.find("Where each variant breaks"), std::string::npos);
  EXPECT_NE(md.find("## Physical properties (on the device)"), std::string::npos);
  EXPECT_NE(md.find("| lecture | claimed, holds | not claimed, does not hold"), std::string::npos)
      << "the lecture's row: non-negative as claimed, not reciprocal\n"
      << md;
  EXPECT_FALSE(json["variants"][0]["physical_properties"].empty());
  EXPECT_NE(md.find(r.device.driverInfo), std::string::npos);
  fs::remove_all(dir);
}

TEST(CompareRun, UnknownBaselineIsAUserError) {
  std::string why;
  auto backend = vulkanOrNull(&why);
  if (!backend) GTEST_SKIP() << "no Vulkan device: " << why;
  CompareRequest req;
  req.variants = {variantOf(presetKey("lecture"), "")};
  req.baseline = "no-such-variant";
  EXPECT_THROW(runCompare(req, *backend), UserError);
}

}  // namespace
}  // namespace brdfgen::compare
