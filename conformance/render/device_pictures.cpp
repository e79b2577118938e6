#include "conformance/render/render.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "conformance/backends/vulkan_graphics.h"
#include "conformance/judge/verdict.h"
#include "conformance/kernel/kernel.h"
#include "conformance/parallel.h"
#include "conformance/vectors/vectors.h"
#include "gen/emitter.h"
#include "model/error.h"
#include "model/format.h"
#include "model/precision.h"
#include "model/terms.h"

namespace brdfgen::render {
namespace {

constexpr double kPi = std::numbers::pi;

using ref::formatOf;

// Host values the device receives exactly: rounded to the precision first, as check does.
float rounded(float x, Precision p) {
  return p == Precision::fp16 ? static_cast<float>(ref::roundNearest(x, ref::Format::fp16)) : x;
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

std::string kernelLabel(const VariantUnderTest& t, const char* what) {
  return fmt::format("{} ({}, {}) {}", t.label.empty() ? "variant" : t.label, name(t.lang), name(t.precision), what);
}

// The check kernel of the target in the given stage, as check loads it.
std::unique_ptr<backends::Program> checkProgram(backends::Backend& backend, const VariantUnderTest& t, Stage stage,
                                                const char* what) {
  const std::string label = kernelLabel(t, what);
  if (stage == Stage::fragment)
    return backends::fragmentCheckProgram(
        backend, conformance::buildFragmentCheckKernel(includeOf(t), t.lang, t.precision, label));
  return backend.load(conformance::buildCheckKernel(includeOf(t), t.lang, t.precision,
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

}  // namespace

std::string includeOf(const VariantUnderTest& t) {
  return t.includeText.empty() ? emitInclude(t.key, {t.lang, t.precision, t.label}).text : t.includeText;
}

Shaded shadeSpheres(backends::Backend& backend, const VariantUnderTest& target, const SphereChart& chart, int cell,
                    const std::vector<Light>& lights) {
  if (target.lang != Language::glsl)
    throw UserError("render draws spheres with the GLSL include (the sphere shader is GLSL); use --lang glsl");
  if (cell < 8 || cell > 1024)
    throw UserError(fmt::format("--size {} is out of range; use 8..1024 pixels per sphere", cell));
  if (static_cast<int>(chart.cells.size()) != chart.cols * chart.rows)
    throw std::logic_error("sphere chart: cells != cols * rows");
  VariantUnderTest t = target;
  t.key = resolvedFor(target.key, target.precision);
  CompileRequest req;
  req.lang = Language::glsl;
  req.stage = Stage::fragment;
  req.source = sphereShader(t.precision);
  req.label = kernelLabel(t, "spheres [fragment]");
  req.includes["brdf_direct.glsl"] = includeOf(t);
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

FloatImage Lobes::asImage() const {
  FloatImage img(static_cast<int>(thetaL.size()), static_cast<int>(roughnesses.size()));
  for (size_t r = 0; r < roughnesses.size(); ++r)
    for (size_t s = 0; s < thetaL.size(); ++s)
      for (int c = 0; c < 3; ++c) img.at(int(s), int(r))[c] = value[r][s];
  return img;
}

Lobes computeLobes(backends::Backend& backend, const VariantUnderTest& target, Stage stage, const Material& material,
                   const std::vector<float>& roughnesses, double thetaVDegrees, int samples) {
  VariantUnderTest t = target;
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

FloatImage ErrorMap::asImage() const {
  FloatImage img(size, size);
  for (size_t p = 0; p < units.size(); ++p)
    for (int c = 0; c < 3; ++c) img.rgb[p * 3 + c] = nonFinite[p] ? std::numeric_limits<float>::quiet_NaN() : units[p];
  return img;
}

ErrorMap computeErrorMap(backends::Backend& backend, const VariantUnderTest& target, Stage stage,
                         const Material& material, int size) {
  VariantUnderTest t = target;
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
  // judged several at a time (judgeBatch: judge()'s judgements), in blocks over the cores
  std::vector<conformance::Judgement> judged(n);
  constexpr size_t kBlock = 64;
  conformance::parallelFor((n + kBlock - 1) / kBlock, [&](size_t b) {
    const size_t first = b * kBlock, count = std::min(kBlock, n - first);
    conformance::judgeBatch(plan, t.key, format, std::span<const vectors::BrdfInput>(inputs).subspan(first, count),
                            &out[first * 3], 3, &judged[first]);
  });
  for (size_t i = 0; i < n; ++i) {
    const conformance::Judgement& j = judged[i];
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

}  // namespace brdfgen::render
