#include "conformance/render/render.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "conformance/backends/vulkan_graphics.h"
#include "conformance/judge/verdict.h"
#include "conformance/kernel/kernel.h"
#include "conformance/vectors/vectors.h"
#include "gen/emitter.h"
#include "model/error.h"
#include "model/format.h"
#include "model/precision.h"
#include "model/terms.h"

namespace brdfgen::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

using ref::formatOf;

// Host values the device receives exactly: rounded to the precision first, as check does.
float rounded(float x, Precision p) {
  return p == Precision::fp16 ? static_cast<float>(ref::roundNearest(x, ref::Format::fp16)) : x;
}

std::array<float, 3> normalized(std::array<float, 3> v) {
  const double len = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
  return {float(v[0] / len), float(v[1] / len), float(v[2] / len)};
}

std::string sphereShader(Precision prec) {
  const Syntax s(Language::glsl, prec);
  const std::string r3 = s.identifier("real3"), r = s.identifier("real");
  return fmt::format(R"(#version 450
#extension GL_GOOGLE_include_directive : require
#include "brdf_direct.glsl"

// Per cell 8 floats: albedo.rgb, roughness, metalness, f0.rgb; then per light 6 floats:
// the direction to the light and its radiance.
layout(std430, set = 0, binding = 0) readonly buffer BrdfScene {{ float brdf_scene[]; }};
layout(push_constant) uniform BrdfPush {{ uint cols; uint rows; uint cell; uint lights; }} brdf_push;
layout(location = 0) out vec4 brdf_radiance;
layout(location = 1) out vec4 brdf_normal;

{r3} brdf_get3(uint at) {{ return {r3}(vec3(brdf_scene[at], brdf_scene[at + 1u], brdf_scene[at + 2u])); }}

void main()
{{
    brdf_radiance = vec4(0.0);
    brdf_normal = vec4(0.0);
    uvec2 px = uvec2(gl_FragCoord.xy);
    uint cx = px.x / brdf_push.cell, cy = px.y / brdf_push.cell;
    if (cx >= brdf_push.cols || cy >= brdf_push.rows) return;
    // An orthographic camera looking down -z at a sphere of radius 0.9 in the middle of
    // the cell; the ray through the pixel centre, intersected with the sphere.
    float size = float(brdf_push.cell);
    vec2 q = (gl_FragCoord.xy - vec2(float(cx), float(cy)) * size) / size * 2.0 - 1.0;
    vec3 o = vec3(q.x, -q.y, 2.0), d = vec3(0.0, 0.0, -1.0);
    float radius = 0.9;
    float b = dot(o, d), c = dot(o, o) - radius * radius, disc = b * b - c;
    if (disc < 0.0) return;
    vec3 hit = o + (-b - sqrt(disc)) * d;
    {r3} n = {r3}(normalize(hit));
    {r3} v = {r3}(-d);
    uint m = (cy * brdf_push.cols + cx) * 8u;
    uint lb = brdf_push.cols * brdf_push.rows * 8u;
    vec3 sum = vec3(0.0);
    for (uint k = 0u; k < brdf_push.lights; ++k) {{
        uint at = lb + 6u * k;
        vec3 e = vec3(brdf_scene[at + 3u], brdf_scene[at + 4u], brdf_scene[at + 5u]);
        sum += vec3(brdf_direct(n, v, brdf_get3(at), brdf_get3(m), {r}(brdf_scene[m + 3u]), {r}(brdf_scene[m + 4u]),
                                brdf_get3(m + 5u))) * e;
    }}
    brdf_radiance = vec4(sum, 1.0);
    brdf_normal = vec4(vec3(n), 1.0);
}}
)",
                     fmt::arg("r3", r3), fmt::arg("r", r));
}

std::string kernelLabel(const Target& t, const char* what) {
  return fmt::format("{} ({}, {}) {}", t.label.empty() ? "variant" : t.label, name(t.lang), name(t.precision), what);
}

// The check kernel of the target in the given stage, as check loads it.
std::unique_ptr<backends::Program> checkProgram(backends::Backend& backend, const Target& t, Stage stage,
                                                const char* what) {
  const std::string label = kernelLabel(t, what);
  if (stage == Stage::fragment)
    return backends::fragmentCheckProgram(
        backend, conformance::buildFragmentCheckKernel(t.include(), t.lang, t.precision, label));
  return backend.load(conformance::buildCheckKernel(t.include(), t.lang, t.precision,
                                                    conformance::apiOf(backend.device().backend), label));
}

vectors::BrdfInput inputOf(const Material& m, std::array<float, 3> n, std::array<float, 3> v, std::array<float, 3> l) {
  vectors::BrdfInput in{};
  for (int c = 0; c < 3; ++c) {
    in.n[c] = n[c];
    in.v[c] = v[c];
    in.l[c] = l[c];
    in.albedo[c] = m.albedo[c];
    in.f0[c] = m.f0[c];
  }
  in.roughness = m.roughness;
  in.metalness = m.metalness;
  return in;
}

std::vector<float> runVectors(backends::Program& program, const std::vector<vectors::BrdfInput>& inputs) {
  std::vector<float> out(inputs.size() * vectors::kOutputFloats);
  program.run(std::span<const float>(&inputs[0].n[0], inputs.size() * vectors::kInputFloats), out,
              static_cast<uint32_t>(inputs.size()));
  return out;
}

void caption(Canvas& c, int y, const std::vector<std::string>& lines) {
  for (const auto& line : lines) {
    drawText(c, 6, y, line, kWhite);
    y += 10;
  }
}

// Horizontal colour bar: `stops` colours left to right, with tick labels under it.
void colourBar(Canvas& c, int x, int y, int w, const std::vector<std::string>& ticks, bool logRamp) {
  for (int i = 0; i < w; ++i) c.fill(x + i, y, 1, 10, ramp(double(i) / (w - 1)));
  (void)logRamp;
  for (size_t k = 0; k < ticks.size(); ++k) {
    const int tx = x + static_cast<int>(std::lround(double(k) * (w - 1) / std::max<size_t>(1, ticks.size() - 1)));
    c.fill(tx, y + 10, 1, 3, kWhite);
    drawText(c, std::clamp(tx - textWidth(ticks[k]) / 2, 0, c.width - textWidth(ticks[k])), y + 15, ticks[k], kWhite);
  }
}

}  // namespace

std::string Target::include() const {
  return includeText.empty() ? emitInclude(key, {lang, precision, label}).text : includeText;
}

std::vector<Light> defaultLights() {
  return {{normalized({-0.5f, 0.6f, 0.62f}), {1.8f, 1.76f, 1.66f}},
          {normalized({0.8f, -0.1f, 0.6f}), {0.35f, 0.38f, 0.45f}}};
}

SphereChart roughnessMetalnessGrid(int cols, int rows, std::array<float, 3> albedo) {
  SphereChart chart;
  chart.title = "roughness across, metalness down";
  chart.cols = cols;
  chart.rows = rows;
  for (int y = 0; y < rows; ++y) {
    const float metal = rows > 1 ? float(y) / float(rows - 1) : 0.0f;
    chart.rowLabels.push_back(fmt::format("M {:.2f}", metal));
    for (int x = 0; x < cols; ++x) {
      const float rough = cols > 1 ? 0.05f + 0.95f * float(x) / float(cols - 1) : 0.5f;
      if (y == 0) chart.colLabels.push_back(fmt::format("R {:.2f}", rough));
      Material m;
      m.name = fmt::format("r{:.2f} m{:.2f}", rough, metal);
      m.albedo = albedo;
      m.roughness = rough;
      m.metalness = metal;
      for (int c = 0; c < 3; ++c) m.f0[c] = 0.04f + (albedo[c] - 0.04f) * metal;
      chart.cells.push_back(m);
    }
  }
  return chart;
}

SphereChart f0Chart(float roughness) {
  // ../shared/seed/pbr-direct-light-lecture.md, "F0 charts" (and "Plastic F0 = 0.04").
  const std::pair<const char*, float> dielectrics[] = {
      {"Ice", 0.017908907f},  {"Alcohol", 0.01995505f},  {"Water", 0.020373188f},  {"Milk", 0.022181983f},
      {"Skin", 0.028f},       {"Plastic", 0.04f},        {"Glass", 0.04f},         {"Quartz", 0.045593921f},
      {"Ruby", 0.077271957f}, {"Crystal", 0.111111111f}, {"Diamond", 0.171968833f}};
  const std::pair<const char*, std::array<float, 3>> metals[] = {
      {"Silver", {0.971519f, 0.959915f, 0.915324f}},   {"Aluminium", {0.913183f, 0.921494f, 0.924524f}},
      {"Gold", {1.0f, 0.765557f, 0.336057f}},          {"Copper", {0.955008f, 0.637427f, 0.538163f}},
      {"Chromium", {0.549585f, 0.556114f, 0.554256f}}, {"Nickel", {0.659777f, 0.608679f, 0.525649f}},
      {"Titanium", {0.541931f, 0.496791f, 0.449419f}}, {"Cobalt", {0.662124f, 0.654864f, 0.633732f}},
      {"Platinum", {0.672411f, 0.637331f, 0.585456f}}};
  SphereChart chart;
  chart.title = fmt::format("lecture F0 chart, roughness {:.2f}: dielectrics (albedo 0.05), metals", roughness);
  chart.cols = static_cast<int>(std::size(dielectrics));
  chart.rows = 2;
  for (const auto& [label, f0] : dielectrics) {
    Material m;
    m.name = label;
    m.albedo = {0.05f, 0.05f, 0.05f};  // dark, so the specular difference between F0s shows
    m.roughness = roughness;
    m.metalness = 0;
    m.f0 = {f0, f0, f0};
    chart.cells.push_back(m);
  }
  for (int i = 0; i < chart.cols; ++i) {
    Material m;
    if (i < static_cast<int>(std::size(metals))) {
      m.name = metals[i].first;
      m.albedo = m.f0 = metals[i].second;
      m.metalness = 1;
    } else {
      m.name = "";  // an empty cell: black albedo, no F0
      m.albedo = m.f0 = {0, 0, 0};
      m.metalness = 1;
    }
    m.roughness = roughness;
    chart.cells.push_back(m);
  }
  return chart;
}

Shaded shadeSpheres(backends::Backend& backend, const Target& target, const SphereChart& chart, int cell,
                    const std::vector<Light>& lights) {
  if (target.lang != Language::glsl)
    throw UserError("render draws spheres with the GLSL include (the sphere shader is GLSL); use --lang glsl");
  if (cell < 8 || cell > 1024)
    throw UserError(fmt::format("--size {} is out of range; use 8..1024 pixels per sphere", cell));
  if (static_cast<int>(chart.cells.size()) != chart.cols * chart.rows)
    throw std::logic_error("sphere chart: cells != cols * rows");
  Target t = target;
  t.key = resolvedFor(target.key, target.precision);
  CompileRequest req;
  req.lang = Language::glsl;
  req.stage = Stage::fragment;
  req.source = sphereShader(t.precision);
  req.label = kernelLabel(t, "spheres [fragment]");
  req.includes["brdf_direct.glsl"] = t.include();
  backends::GraphicsSource src;
  src.vertexSpirv = conformance::fullScreenVertexSpirv();
  src.fragmentSpirv = compile(req).words;
  src.colourTargets = 2;
  src.pushBytes = 16;
  src.usesFloat16 = t.precision == Precision::fp16;
  src.label = req.label;
  auto program = backends::loadGraphics(backend, src);

  const size_t floats = chart.cells.size() * 8 + lights.size() * 6;
  std::span<float> in = program->mapInput(floats);
  size_t at = 0;
  const auto put = [&](float x) { in[at++] = rounded(x, t.precision); };
  for (const Material& m : chart.cells) {
    for (float x : m.albedo) put(x);
    put(m.roughness);
    put(m.metalness);
    for (float x : m.f0) put(x);
  }
  for (const Light& l : lights) {
    for (float x : l.toLight) put(x);
    for (float x : l.radiance) in[at++] = x;  // fp32 in the shader
  }
  const uint32_t w = static_cast<uint32_t>(chart.cols * cell), h = static_cast<uint32_t>(chart.rows * cell);
  const uint32_t push[4] = {static_cast<uint32_t>(chart.cols), static_cast<uint32_t>(chart.rows),
                            static_cast<uint32_t>(cell), static_cast<uint32_t>(lights.size())};
  const auto targets = program->draw(w, h, std::as_bytes(std::span(push)));
  Shaded out{FloatImage(int(w), int(h)), FloatImage(int(w), int(h)), std::vector<uint8_t>(size_t(w) * h)};
  for (size_t p = 0; p < size_t(w) * h; ++p) {
    for (int c = 0; c < 3; ++c) {
      out.radiance.rgb[p * 3 + c] = targets[0][p * 4 + c];
      out.normal.rgb[p * 3 + c] = targets[1][p * 4 + c];
    }
    out.hit[p] = targets[1][p * 4 + 3] == 1.0f;
  }
  return out;
}

Canvas layoutChart(const SphereChart& chart, const Shaded& shaded, int cell, const std::vector<std::string>& lines,
                   double exposure) {
  const int left = chart.rowLabels.empty() ? 4 : 50, top = 26, bottom = 8 + 10 * static_cast<int>(lines.size() + 1);
  int w = std::max(left + shaded.radiance.width + 4, 8 + textWidth(chart.title));
  for (const auto& line : lines) w = std::max(w, 8 + textWidth(line));
  w = std::max(w, 8 + textWidth(fmt::format("{}, exposure {:g}", kToneMapName, exposure)));
  Canvas c(w, top + shaded.radiance.height + bottom + (chart.colLabels.empty() ? 10 : 0), kBackground);
  drawText(c, 6, 4, chart.title, kWhite);
  c.blit(toneMapped(shaded.radiance, exposure), left, top);
  for (int x = 0; x < static_cast<int>(chart.colLabels.size()); ++x) {
    const std::string& s = chart.colLabels[x];
    drawText(c, left + x * cell + (cell - textWidth(s)) / 2, top - 10, s, kWhite);
  }
  for (int y = 0; y < static_cast<int>(chart.rowLabels.size()); ++y)
    drawText(c, 4, top + y * cell + cell / 2 - 3, chart.rowLabels[y], kWhite);
  int y = top + shaded.radiance.height + 3;
  if (chart.colLabels.empty()) {  // each cell's own name under it
    for (int i = 0; i < static_cast<int>(chart.cells.size()); ++i) {
      const std::string& s = chart.cells[i].name;
      const int cx = left + (i % chart.cols) * cell + (cell - textWidth(s)) / 2;
      const int cy = top + (i / chart.cols) * cell + cell - 8;
      drawText(c, std::max(cx, left + (i % chart.cols) * cell), cy, s.substr(0, size_t(cell / kGlyphAdvance)), kWhite);
    }
    y += 4;
  }
  std::vector<std::string> all = lines;
  all.push_back(fmt::format("{}, exposure {:g}", kToneMapName, exposure));
  caption(c, y, all);
  return c;
}

FloatImage relativeDifference(const Shaded& a, const Shaded& b) {
  FloatImage d(a.radiance.width, a.radiance.height);
  for (size_t p = 0; p < a.hit.size(); ++p) {
    float worst = 0;
    if (a.hit[p] || b.hit[p])
      for (int c = 0; c < 3; ++c) {
        const float x = a.radiance.rgb[p * 3 + c], y = b.radiance.rgb[p * 3 + c];
        if (!std::isfinite(x) || !std::isfinite(y)) {
          worst = std::numeric_limits<float>::quiet_NaN();
          break;
        }
        const double mag = std::max(std::fabs(double(x)), std::fabs(double(y)));
        if (mag > 0) worst = std::max(worst, float(std::fabs(double(x) - y) / mag));
      }
    for (int c = 0; c < 3; ++c) d.rgb[p * 3 + c] = worst;
  }
  return d;
}

Canvas layoutVersus(const SphereChart& chart, const Shaded& a, const Shaded& b, const FloatImage& diff, int cell,
                    const std::string& nameA, const std::string& nameB, const std::vector<std::string>& lines) {
  const int pw = a.radiance.width, ph = a.radiance.height, gap = 8, top = 26;
  int w = 3 * pw + 4 * gap;
  for (const auto& line : lines) w = std::max(w, 8 + textWidth(line));
  const int bottom = 46 + 10 * static_cast<int>(lines.size() + 1);
  Canvas c(w, top + ph + bottom, kBackground);
  c.blit(toneMapped(a.radiance), gap, top);
  c.blit(toneMapped(b.radiance), 2 * gap + pw, top);
  Canvas heat(pw, ph, kBackground);
  for (int y = 0; y < ph; ++y)
    for (int x = 0; x < pw; ++x) {
      const size_t p = size_t(y) * pw + x;
      if (!a.hit[p] && !b.hit[p]) continue;
      const float d = diff.at(x, y)[0];
      if (!std::isfinite(d))
        heat.set(x, y, kNonFinite);
      else
        heat.set(x, y, ramp(d <= 0 ? 0.0 : (std::log10(double(d)) + 4.0) / 4.0));
    }
  c.blit(heat, 3 * gap + 2 * pw, top);
  drawText(c, gap, 6, nameA, kWhite);
  drawText(c, 2 * gap + pw, 6, nameB, kWhite);
  drawText(c, 3 * gap + 2 * pw, 6, "relative difference", kWhite);
  (void)chart;
  (void)cell;
  const int barY = top + ph + 6, barX = 3 * gap + 2 * pw, barW = std::max(pw - 70, 60);
  colourBar(c, barX, barY, barW, {"<=1E-4", "1E-3", "1E-2", "0.1", "1"}, true);
  c.fill(barX + barW + 12, barY, 10, 10, kNonFinite);
  drawText(c, barX + barW + 26, barY + 2, "NAN/INF", kWhite);
  double worst = 0;
  size_t nonFinite = 0;
  for (size_t p = 0; p < a.hit.size(); ++p) {
    const float d = diff.rgb[p * 3];
    if (!std::isfinite(d))
      ++nonFinite;
    else
      worst = std::max(worst, double(d));
  }
  std::vector<std::string> all = lines;
  all.push_back(fmt::format("max relative difference {:.3g}, {} NaN/inf pixels; |a-b|/max(|a|,|b|), log scale", worst,
                            nonFinite));
  all.push_back(fmt::format("{}, exposure 1", kToneMapName));
  caption(c, barY + 30, all);
  return c;
}

FloatImage Lobes::asImage() const {
  FloatImage img(static_cast<int>(thetaL.size()), static_cast<int>(roughnesses.size()));
  for (size_t r = 0; r < roughnesses.size(); ++r)
    for (size_t s = 0; s < thetaL.size(); ++s)
      for (int c = 0; c < 3; ++c) img.at(int(s), int(r))[c] = value[r][s];
  return img;
}

Lobes computeLobes(backends::Backend& backend, const Target& target, Stage stage, const Material& material,
                   const std::vector<float>& roughnesses, double thetaVDegrees, int samples) {
  Target t = target;
  t.key = resolvedFor(target.key, target.precision);
  Lobes lobes;
  lobes.thetaVDegrees = thetaVDegrees;
  lobes.roughnesses = roughnesses;
  const double tv = thetaVDegrees * kPi / 180;
  const std::array<float, 3> n{0, 0, 1}, v{float(-std::sin(tv)), 0, float(std::cos(tv))};
  std::vector<vectors::BrdfInput> inputs;
  for (int s = 0; s < samples; ++s) lobes.thetaL.push_back((-90.0 + 180.0 * s / (samples - 1)) * kPi / 180);
  for (float r : roughnesses)
    for (double tl : lobes.thetaL) {
      Material m = material;
      m.roughness = r;
      inputs.push_back(conformance::roundInput(inputOf(m, n, v, {float(std::sin(tl)), 0, float(std::cos(tl))}),
                                               formatOf(t.precision)));
    }
  auto program = checkProgram(backend, t, stage, "lobes");
  const std::vector<float> out = runVectors(*program, inputs);
  for (size_t r = 0; r < roughnesses.size(); ++r) {
    lobes.value.emplace_back();
    for (size_t s = 0; s < lobes.thetaL.size(); ++s) {
      const float* o = &out[(r * lobes.thetaL.size() + s) * 3];
      lobes.value.back().push_back(0.2126f * o[0] + 0.7152f * o[1] + 0.0722f * o[2]);
    }
  }
  return lobes;
}

Canvas layoutLobes(const Lobes& lobes, const std::vector<std::string>& lines, int size) {
  const int top = 22, bottom = 12 + 10 * static_cast<int>(lines.size() + lobes.roughnesses.size() + 1);
  int w = 2 * size + 20;
  for (const auto& line : lines) w = std::max(w, 8 + textWidth(line));
  Canvas c(w, top + size + 10 + bottom, kBackground);
  const double cx = c.width / 2.0, cy = top + size, radius = size - 4;
  drawText(c, 6, 6, fmt::format("f_r cos(theta_l) in the plane of incidence, theta_v = {:g} deg", lobes.thetaVDegrees),
           kWhite);
  // polar grid: half circles at 0.25 .. 1 of each curve's peak, rays every 30 degrees
  for (double f : {0.25, 0.5, 0.75, 1.0})
    for (int a = 0; a < 180; ++a) {
      const double t0 = a * kPi / 180, t1 = (a + 1) * kPi / 180;
      c.line(cx - radius * f * std::cos(t0), cy - radius * f * std::sin(t0), cx - radius * f * std::cos(t1),
             cy - radius * f * std::sin(t1), Rgb8{60, 60, 66});
    }
  for (int a = -90; a <= 90; a += 30) {
    const double t = a * kPi / 180;
    c.line(cx, cy, cx + radius * std::sin(t), cy - radius * std::cos(t), Rgb8{60, 60, 66});
  }
  c.line(cx - radius, cy, cx + radius, cy, kGrey);  // the surface
  const double tv = lobes.thetaVDegrees * kPi / 180;
  c.line(cx, cy, cx - radius * std::sin(tv), cy - radius * std::cos(tv), kWhite, 1);  // v
  drawText(c, static_cast<int>(cx - radius * std::sin(tv)) - 10, static_cast<int>(cy - radius * std::cos(tv)) - 10, "V",
           kWhite);
  std::vector<std::string> legend;
  for (size_t r = 0; r < lobes.roughnesses.size(); ++r) {
    const Rgb8 colour = ramp(0.15 + 0.85 * double(r) / std::max<size_t>(1, lobes.roughnesses.size() - 1));
    float peak = 0;
    for (float x : lobes.value[r])
      if (std::isfinite(x)) peak = std::max(peak, x);
    for (size_t s = 0; s + 1 < lobes.thetaL.size(); ++s) {
      const float a = lobes.value[r][s], b = lobes.value[r][s + 1];
      if (!std::isfinite(a) || !std::isfinite(b) || peak <= 0) continue;
      const double ra = radius * a / peak, rb = radius * b / peak;
      const double ta = lobes.thetaL[s], tb = lobes.thetaL[s + 1];
      c.line(cx + ra * std::sin(ta), cy - ra * std::cos(ta), cx + rb * std::sin(tb), cy - rb * std::cos(tb), colour, 2);
    }
    const int ly = top + size + 14 + static_cast<int>(r) * 10;
    c.fill(6, ly, 14, 7, colour);
    drawText(
        c, 26, ly,
        fmt::format("roughness {:.2f}: peak {:.4g} (each curve scaled to its own peak)", lobes.roughnesses[r], peak),
        kWhite);
  }
  caption(c, top + size + 18 + static_cast<int>(lobes.roughnesses.size()) * 10, lines);
  return c;
}

FloatImage ErrorMap::asImage() const {
  FloatImage img(size, size);
  for (size_t p = 0; p < units.size(); ++p)
    for (int c = 0; c < 3; ++c) img.rgb[p * 3 + c] = nonFinite[p] ? std::numeric_limits<float>::quiet_NaN() : units[p];
  return img;
}

ErrorMap computeErrorMap(backends::Backend& backend, const Target& target, Stage stage, const Material& material,
                         int size) {
  Target t = target;
  t.key = resolvedFor(target.key, target.precision);
  const ref::Format format = formatOf(t.precision);
  ErrorMap map;
  map.size = size;
  std::vector<vectors::BrdfInput> inputs;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      // cell centres, so 0 and 90 degrees themselves (where the spec allows anything) are not drawn
      const double tv = (x + 0.5) / size * kPi / 2, tl = (y + 0.5) / size * kPi / 2;
      inputs.push_back(
          conformance::roundInput(inputOf(material, {0, 0, 1}, {float(-std::sin(tv)), 0, float(std::cos(tv))},
                                          {float(std::sin(tl)), 0, float(std::cos(tl))}),
                                  format));
    }
  auto program = checkProgram(backend, t, stage, "error map");
  const std::vector<float> out = runVectors(*program, inputs);
  const TermPlan plan = planFor(t.key);
  const size_t n = inputs.size();
  map.units.resize(n);
  map.verdict.resize(n);
  map.nonFinite.resize(n);
  map.unbounded.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const conformance::Judgement j = conformance::judge(plan, t.key, format, inputs[i], &out[i * 3]);
    double units = 0;
    for (int c = 0; c < 3; ++c) {
      const double d = j.device[c], r = j.reference[c];
      const double side = d >= r ? j.hi[c] - r : r - j.lo[c];
      const double e = std::fabs(d - r);
      if (e == 0) continue;
      units = std::max(units, side > 0 ? e / side : std::numeric_limits<double>::infinity());
    }
    map.units[i] = static_cast<float>(units);
    map.verdict[i] = static_cast<uint8_t>(j.verdict);
    map.nonFinite[i] = j.deviceNonFinite;
    map.unbounded[i] = j.unbounded;
    if (j.verdict == conformance::Verdict::pass) ++map.pass;
    if (j.verdict == conformance::Verdict::warn) ++map.warn;
    if (j.verdict == conformance::Verdict::fail) ++map.fail;
  }
  return map;
}

Canvas layoutErrorMap(const ErrorMap& map, const std::vector<std::string>& lines, int scale) {
  const Rgb8 warn{255, 160, 0}, fail{220, 30, 30}, unbounded{110, 110, 110};
  const int side = map.size * scale, left = 50, top = 24;
  const std::string stats =
      fmt::format("{} inside, {} warn, {} fail of {}; colour = |dev - model| / (interval edge - model)", map.pass,
                  map.warn, map.fail, map.units.size());
  int w = std::max(left + side + 150, 8 + textWidth(stats));
  for (const auto& line : lines) w = std::max(w, 8 + textWidth(line));
  Canvas c(w, top + side + 40 + 10 * int(lines.size() + 2), kBackground);
  drawText(c, 6, 6, "device error in tolerance units over (theta_v, theta_l)", kWhite);
  for (int y = 0; y < map.size; ++y)
    for (int x = 0; x < map.size; ++x) {
      const size_t p = size_t(y) * map.size + x;
      Rgb8 col = ramp(map.units[p]);
      if (map.unbounded[p]) col = unbounded;
      if (map.verdict[p] == uint8_t(conformance::Verdict::warn)) col = warn;
      if (map.verdict[p] == uint8_t(conformance::Verdict::fail)) col = fail;
      if (map.nonFinite[p] && map.verdict[p] != uint8_t(conformance::Verdict::pass)) col = kNonFinite;
      c.fill(left + x * scale, top + y * scale, scale, scale, col);
    }
  drawText(c, left, top + side + 4, "THETA_V 0 -> 90", kWhite);
  drawText(c, 2, top, "THETA_L", kWhite);
  drawText(c, 2, top + 10, "0", kWhite);
  drawText(c, 2, top + side - 8, "90", kWhite);
  // legend
  const int lx = left + side + 10;
  for (int i = 0; i < 60; ++i) c.fill(lx + i, top, 1, 10, ramp(i / 59.0));
  drawText(c, lx, top + 13, "0   INSIDE   1", kWhite);
  const std::pair<Rgb8, std::string> keys[] = {{warn, fmt::format("WARN {}", map.warn)},
                                               {fail, fmt::format("FAIL {}", map.fail)},
                                               {kNonFinite, "NAN/INF"},
                                               {unbounded, "SPEC: ANY"}};
  int ky = top + 30;
  for (const auto& [col, text] : keys) {
    c.fill(lx, ky, 10, 10, col);
    drawText(c, lx + 14, ky + 2, text, kWhite);
    ky += 14;
  }
  std::vector<std::string> all = lines;
  all.push_back(stats);
  caption(c, top + side + 18, all);
  return c;
}

}  // namespace brdfgen::render
