// `brdfgen render`: sphere charts through the graphics path, judged per pixel
// with the check's tolerance model; determinism; the error map of a broken include; the
// encoders; the CLI's files and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "conformance/judge/verdict.h"
#include "conformance/render/compare_pictures.h"
#include "conformance/render/image.h"
#include "conformance/render/render.h"
#include "conformance/tests/cli_runner.h"
#include "conformance/tests/device_test.h"
#include "gen/emitter.h"
#include "model/error.h"
#include "model/presets.h"
#include "model/terms.h"

namespace brdfgen {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

render::VariantUnderTest lectureTarget(Precision p = Precision::fp32) {
  render::VariantUnderTest t;
  t.key = presetKey("lecture");
  t.label = "lecture";
  t.precision = p;
  return t;
}

// The lecture include with one mistake (template vocabulary, spelled for the target).
std::string withMistake(Precision p, const char* fromText, const char* toText) {
  const Syntax syntax(Language::glsl, p);
  std::string include = emitInclude(presetKey("lecture"), {Language::glsl, p, "lecture"}).text;
  const std::string from = spell(fromText, syntax), to = spell(toText, syntax);
  const size_t at = include.find(from);
  if (at == std::string::npos) throw std::logic_error("the lecture include no longer contains " + from);
  return include.replace(at, from.size(), to);
}

std::string withFresnelExponent4(Precision p) {
  return withMistake(p, "pow(1.0 - VdotH, 5.0)", "pow(1.0 - VdotH, 4.0)");
}

class Render : public testing::SharedVulkanDeviceTest<> {
 protected:
  // One light of unit radiance, so a pixel is exactly brdf_direct(n, v, l, ...) (sum 0 + x * 1).
  static std::vector<render::Light> oneLight() {
    // from the far left (80 degrees from v), so v.h = 0.77 and the Fresnel term matters
    const double len = std::sqrt(0.81 + 0.04 + 0.0324);
    return {{{float(-0.9 / len), float(0.2 / len), float(0.18 / len)}, {1, 1, 1}}};
  }

  struct Golden {
    size_t hit = 0, pass = 0, warn = 0, fail = 0, geometryOff = 0;
  };
  // The small golden-image test: every sphere pixel against the interval the reference
  // gives for the inputs that pixel had (the device's n, v = +z, the light, the cell's
  // material), i.e. the check's tolerance per pixel, not a fixed epsilon. The device's
  // geometry is checked against a double ray-sphere separately.
  static Golden golden(const render::VariantUnderTest& t) {
    const render::SphereChart chart = render::roughnessMetalnessGrid(3, 2);
    const int cell = 16;
    const auto lights = oneLight();
    const auto shaded = render::shadeSpheres(*backend_, t, chart, cell, lights);
    const VariantKey key = resolvedFor(t.key, t.precision);
    const TermPlan plan = planFor(key);
    const ref::Format format = t.precision == Precision::fp16 ? ref::Format::fp16 : ref::Format::fp32;
    Golden g;
    for (int y = 0; y < shaded.radiance.height; ++y)
      for (int x = 0; x < shaded.radiance.width; ++x) {
        // the same ray-sphere in double: a pixel well inside/outside the disc must agree
        const double qx = ((x + 0.5) - (x / cell) * cell) / cell * 2 - 1,
                     qy = -(((y + 0.5) - (y / cell) * cell) / cell * 2 - 1);
        const double disc = 0.81 - qx * qx - qy * qy;
        const bool hit = shaded.hit[size_t(y) * shaded.radiance.width + x];
        if (std::fabs(disc) > 1e-3 && hit != (disc > 0)) ++g.geometryOff;
        if (!hit) continue;
        ++g.hit;
        const double nz = std::sqrt(std::max(disc, 0.0)) + 0.0;
        const float* n = shaded.normal.at(x, y);
        if (disc > 1e-3 && std::fabs(n[0] - qx / 0.9) + std::fabs(n[1] - qy / 0.9) + std::fabs(n[2] - nz / 0.9) > 1e-2)
          ++g.geometryOff;
        const render::Material& m = chart.cells[size_t(y / cell) * chart.cols + x / cell];
        vectors::BrdfInput in{};
        for (int c = 0; c < 3; ++c) {
          in.n[c] = n[c];
          in.l[c] = lights[0].toLight[c];
          in.albedo[c] = m.albedo[c];
          in.f0[c] = m.f0[c];
        }
        in.v[2] = 1;
        in.roughness = m.roughness;
        in.metalness = m.metalness;
        in = conformance::roundInput(in, format);  // as the shader received them
        const auto j = conformance::judge(plan, key, format, in, shaded.radiance.at(x, y));
        (j.verdict == conformance::Verdict::pass   ? g.pass
         : j.verdict == conformance::Verdict::warn ? g.warn
                                                   : g.fail)++;
      }
    return g;
  }
};

TEST_F(Render, GoldenImageInsideThePerPixelTolerance) {
  for (Precision p : {Precision::fp32, Precision::fp16}) {
    if (p == Precision::fp16 && !backend_->device().shaderFloat16) continue;
    SCOPED_TRACE(std::string(name(p)));
    const Golden g = golden(lectureTarget(p));
    EXPECT_GT(g.hit, 6u * 150u);  // six spheres of ~200 pixels each
    EXPECT_EQ(g.geometryOff, 0u);
    EXPECT_EQ(g.fail, 0u) << g.pass << " pass, " << g.warn << " warn";
    // and the same test fails for a broken include: the Fresnel exponent 5 -> 4 in fp32. In
    // fp16 that mistake moves these pixels by less than fp16's tolerance (v.h = 0.77 is
    // fixed over the image: F changes by 7% on dielectrics whose specular is a few percent
    // of the pixel, and by < 0.1% on metals), so fp16 shows it can fail with pi missing in D.
    render::VariantUnderTest broken = lectureTarget(p);
    broken.includeText = p == Precision::fp32 ? withFresnelExponent4(p)
                                              : withMistake(p, "return a2 / (PI * denomToSquare * denomToSquare);",
                                                            "return a2 / (denomToSquare * denomToSquare);");
    const Golden b = golden(broken);
    EXPECT_GT(b.fail, b.hit / 10) << b.pass << " pass, " << b.warn << " warn, " << b.fail << " fail";
  }
}

TEST_F(Render, FloatImagesAreTheSameBytesOnReRun) {
  const auto chart = render::roughnessMetalnessGrid(4, 2);
  const auto a = render::shadeSpheres(*backend_, lectureTarget(), chart, 24, render::defaultLights());
  const auto b = render::shadeSpheres(*backend_, lectureTarget(), chart, 24, render::defaultLights());
  ASSERT_EQ(a.radiance.rgb.size(), b.radiance.rgb.size());
  EXPECT_EQ(std::memcmp(a.radiance.rgb.data(), b.radiance.rgb.data(), a.radiance.rgb.size() * sizeof(float)), 0);
  EXPECT_EQ(render::encodePfm(a.radiance), render::encodePfm(b.radiance));
  EXPECT_EQ(render::encodePng(render::layoutChart(chart, a, 24, {"x"})),
            render::encodePng(render::layoutChart(chart, b, 24, {"x"})));
  // not trivially equal: the spheres are lit and differ from cell to cell
  EXPECT_NE(a.radiance.at(12, 12)[0], a.radiance.at(36, 12)[0]);
  EXPECT_GT(a.radiance.at(12, 12)[0], 0.0f);
}

// The broken Fresnel exponent acts where 1 - v.h is large: (1-x)^4 and (1-x)^5 part only
// as x = 1 - v.h grows, i.e. toward large theta_v + theta_l (v and l on opposite sides:
// v.h = cos((theta_v + theta_l) / 2)). The error map must show its failures there and
// nowhere near v.h = 1; the unbroken include's map has none.
TEST_F(Render, BrokenIncludeFailsWhereTheBrokenTermActs) {
  render::Material plastic;
  plastic.albedo = {0.8f, 0.3f, 0.2f};
  plastic.roughness = 0.3f;
  const int size = 32;
  const auto good = render::computeErrorMap(*backend_, lectureTarget(), Stage::compute, plastic, size);
  EXPECT_EQ(good.fail, 0u);
  EXPECT_EQ(good.pass + good.warn + good.fail, size_t(size) * size);
  for (Stage stage : {Stage::compute, Stage::fragment}) {
    SCOPED_TRACE(conformance::name(stage));
    render::VariantUnderTest broken = lectureTarget();
    broken.includeText = withFresnelExponent4(Precision::fp32);
    const auto map = render::computeErrorMap(*backend_, broken, stage, plastic, size);
    ASSERT_GT(map.fail, 0u);
    double actsFailing = 0, actsPassing = 0;
    size_t failing = 0, passing = 0;
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const double tv = (x + 0.5) / size * kPi / 2, tl = (y + 0.5) / size * kPi / 2;
        const double vh = std::cos((tv + tl) / 2), u = 1 - vh;
        const double acts = std::pow(u, 4) - std::pow(u, 5);  // how much the broken term changes F
        const bool fails = map.verdict[size_t(y) * size + x] == uint8_t(conformance::Verdict::fail);
        if (fails) {
          actsFailing += acts;
          ++failing;
          EXPECT_GT(vh, 0.0);
          EXPECT_LT(vh, 0.995) << "a failure at v.h = " << vh << " where (1-v.h)^4 ~ (1-v.h)^5";
        } else {
          actsPassing += acts;
          ++passing;
        }
      }
    ASSERT_GT(passing, 0u);
    EXPECT_GT(actsFailing / failing, 2 * actsPassing / passing);
    // the largest half angles (bottom right) fail
    EXPECT_EQ(map.verdict[size_t(size - 1) * size + size - 1], uint8_t(conformance::Verdict::fail));
  }
}

// compare --out: a grid per variant and a difference map per non-baseline variant, linked.
TEST_F(Render, ComparePicturesAreWrittenAndLinked) {
  compare::CompareResult r;
  r.device = backend_->device();
  r.lang = "glsl";
  r.precision = "fp32";
  for (const char* p : {"lecture", "gltf", "filament"}) {
    compare::VariantResult v;
    v.variant.key = presetKey(p);
    v.variant.label = p;
    r.variants.push_back(v);
  }
  r.baseline = 1;
  const fs::path dir = fs::temp_directory_path() / ("brdfgen_cmp_pictures_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string md = render::writeComparePictures(r, *backend_, dir.string(), 16);
  for (const char* f :
       {"spheres-lecture", "spheres-gltf", "spheres-filament", "diff-lecture-vs-gltf", "diff-filament-vs-gltf"}) {
    EXPECT_TRUE(fs::exists(dir / (std::string(f) + ".png"))) << f;
    EXPECT_TRUE(fs::exists(dir / (std::string(f) + ".pfm"))) << f;
    EXPECT_NE(md.find(std::string("(") + f + ".png)"), std::string::npos) << md;
  }
  EXPECT_FALSE(fs::exists(dir / "diff-gltf-vs-gltf.png"));
  EXPECT_NE(md.find("| gltf | ![spheres-gltf](spheres-gltf.png) | baseline |"), std::string::npos) << md;
  fs::remove_all(dir);
}

TEST(RenderImages, PfmRoundTripsAndPngIsAPng) {
  render::FloatImage img(3, 2);
  for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = float(i) * 0.1f - 0.2f;
  img.rgb[4] = std::numeric_limits<float>::quiet_NaN();
  const std::string pfm = render::encodePfm(img);
  EXPECT_EQ(pfm.substr(0, 12), "PF\n3 2\n-1.0\n");
  const auto back = render::decodePfm(pfm);
  ASSERT_EQ(back.rgb.size(), img.rgb.size());
  EXPECT_EQ(std::memcmp(back.rgb.data(), img.rgb.data(), img.rgb.size() * sizeof(float)), 0);
  EXPECT_THROW(render::decodePfm("P6\n1 1\n255\nabc"), UserError);
  const std::string png = render::encodePng(render::Canvas(5, 4, render::kBackground));
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(uint8_t(png[19]), 5u);  // IHDR width, big-endian
  EXPECT_EQ(uint8_t(png[23]), 4u);
}

TEST(RenderImages, NonFinitePixelsHaveTheirOwnColour) {
  const float nan[3] = {std::numeric_limits<float>::quiet_NaN(), 0, 0}, inf[3] = {INFINITY, 0, 0}, one[3] = {1, 1, 1};
  EXPECT_EQ(render::toneMap(nan).r, render::kNonFinite.r);
  EXPECT_EQ(render::toneMap(nan).g, render::kNonFinite.g);
  EXPECT_EQ(render::toneMap(inf).b, render::kNonFinite.b);
  EXPECT_EQ(render::toneMap(one).r, 188);  // Reinhard 0.5, sRGB-encoded
  // in the difference map
  render::Shaded a{render::FloatImage(2, 1), render::FloatImage(2, 1), {1, 1}}, b = a;
  a.radiance.rgb = {1, 1, 1, 1, 1, 1};
  b.radiance.rgb = {1, 1, 1, std::numeric_limits<float>::quiet_NaN(), 1, 1};
  const auto diff = render::relativeDifference(a, b);
  EXPECT_EQ(diff.rgb[0], 0.0f);
  EXPECT_TRUE(std::isnan(diff.rgb[3]));
  const auto canvas = render::layoutVersus(render::roughnessMetalnessGrid(1, 1), a, b, diff, 2, "a", "b", {});
  const int x = 3 * 8 + 2 * 2 + 1, y = 26;  // the heat map's second pixel
  const uint8_t* px = &canvas.rgb[(size_t(y) * canvas.width + x) * 3];
  EXPECT_EQ(px[0], render::kNonFinite.r);
  EXPECT_EQ(px[1], render::kNonFinite.g);
  EXPECT_EQ(px[2], render::kNonFinite.b);
}

TEST(RenderCli, WritesEveryPictureAndRefusesBadInput) {
  const fs::path dir = fs::temp_directory_path() / ("brdfgen_render_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto bad = testing::runCli("render --preset lecture --stage vertex --out " + dir.string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("unknown stage 'vertex'"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir));
  const auto unwritable = testing::runCli("render --preset lecture --out /proc/brdfgen-no");
  EXPECT_EQ(unwritable.status, 2) << unwritable.err;
  EXPECT_EQ(std::count(unwritable.err.begin(), unwritable.err.end(), '\n'), 1) << unwritable.err;
  const auto run = testing::runCli("render --preset filament --versus gltf --size 16 --out " + dir.string());
  // Skip only when no Vulkan device opens (the loader's message names the package to
  // install); any other error of the render is a failure below.
  if (run.status == 2 && run.err.find("mesa-vulkan-drivers") != std::string::npos) GTEST_SKIP() << run.err;
  ASSERT_EQ(run.status, 0) << run.out << run.err;
  for (const char* stem :
       {"filament-spheres", "filament-f0-chart", "filament-lobes", "filament-error-map", "filament-vs-gltf"})
    for (const char* ext : {".png", ".pfm"}) EXPECT_TRUE(fs::exists(dir / (std::string(stem) + ext))) << stem << ext;
  // re-run: the float images are the same bytes
  const std::string first = testing::slurp((dir / "filament-spheres.pfm").string());
  ASSERT_EQ(testing::runCli("render --preset filament --size 16 --out " + dir.string()).status, 0);
  EXPECT_EQ(testing::slurp((dir / "filament-spheres.pfm").string()), first);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().extension() == ".png" || e.path().extension() == ".pfm", true) << "left behind: " << e.path();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace brdfgen
