#include "conformance/kernel/scene_kernel.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "conformance/kernel/kernel.h"
#include "conformance/vectors/vectors.h"
#include "model/brdf_shade.h"
#include "model/interval.h"
#include "model/math.h"
#include "model/terms.h"

namespace brdfgen::conformance {

uint32_t sceneRecordFloats(const Scene& scene) {
  return kSurfaceFloats + kLightFloats * static_cast<uint32_t>(scene.totalLights());
}

uint32_t sceneSeed(const Scene& scene) {
  return static_cast<uint32_t>(scene.count(LightType::directional)) |
         static_cast<uint32_t>(scene.count(LightType::point)) << 8 |
         static_cast<uint32_t>(scene.count(LightType::spot)) << 16;
}

namespace {

std::string tableLiteral(float f) {
  std::string s = fmt::format("{}", f);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

std::string sceneKernelSource(const Scene& scene, const SceneInclude& inc, const std::string& includeName,
                              const std::vector<float>* table) {
  const bool glsl = inc.lang == Language::glsl;
  const Syntax s(inc.lang, inc.precision);
  const std::string r = s.identifier("real"), r3 = s.identifier("real3");
  const uint32_t S = sceneRecordFloats(scene);
  const auto lights = orderedLights(scene);

  std::string head = versionLines(inc.lang, Api::vulkan);
  if (inc.shade.generic) head += fmt::format("#define BRDF_MAX_LIGHTS {}\n", lights.size());
  head += "#include \"" + includeName + "\"\n\n";

  std::string decl = computeResources(inc.lang, Api::vulkan);
  if (table) {
    // One record, each value jittered by up to +1% per invocation (PCG hash [Jarzynski and
    // Olano 2020]) so that no input is a constant. The table is indexed by constants only:
    // lavapipe compiles a dynamically indexed constant array very slowly.
    std::string values;
    for (size_t i = 0; i < table->size(); ++i)
      values += (i % 8 == 0 ? "\n    " : " ") + tableLiteral((*table)[i]) + ",";
    values.pop_back();
    decl += glsl ? fmt::format("const float brdf_table[{}] = float[{}]({});\nuint brdf_invocation;\n", table->size(),
                               table->size(), values)
                 : fmt::format("static const float brdf_table[{}] = {{{}}};\nstatic uint brdf_invocation;\n",
                               table->size(), values);
    decl +=
        "uint brdf_pcg(uint v)\n{\n    uint state = v * 747796405u + 2891336453u;\n"
        "    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;\n    return (word >> 22u) ^ word;\n}\n";
    decl += std::string("float brdf_input(uint at) { return brdf_table[at] * (1.0 + ") + (glsl ? "float" : "(float)") +
            "(brdf_pcg(brdf_invocation * 131u + at) & 1023u) * 9.765625e-6); }\n";
  } else {
    decl += "float brdf_input(uint at) { return brdf_in[at]; }\n";
  }
  const std::string v3 = glsl ? "vec3" : "float3", v4 = glsl ? "vec4" : "float4";
  decl += fmt::format(
      "{0} brdf_input3(uint at) {{ return {0}(brdf_input(at), brdf_input(at + 1u), brdf_input(at + 2u)); }}\n", v3);
  decl += fmt::format(
      "{0} brdf_input4(uint at) {{ return {0}(brdf_input(at), brdf_input(at + 1u), brdf_input(at + 2u), brdf_input(at + 3u)); }}\n",
      v4);
  const bool takesLights = inc.shade.generic || inc.shade.arrays[0] + inc.shade.arrays[1] + inc.shade.arrays[2] > 0;
  if (takesLights)
    decl +=
        "brdf_Light brdf_loadLight(uint at)\n{\n    brdf_Light L;\n"
        "    L.positionOrDirection_type = brdf_input4(at);\n    L.color_intensity = brdf_input4(at + 4u);\n"
        "    L.direction_range = brdf_input4(at + 8u);\n    L.cone = brdf_input4(at + 12u);\n    return L;\n}\n";

  std::string body;
  body += table ? "    brdf_invocation = i;\n    uint b = 0u;\n" : fmt::format("    uint b = i * {}u;\n", S);
  auto lightAt = [&](size_t index) {
    return fmt::format("brdf_loadLight(b + {}u)", kSurfaceFloats + kLightFloats * index);
  };
  std::string args;
  if (inc.shade.generic) {
    body += "    brdf_Light lights[BRDF_MAX_LIGHTS];\n";
    for (size_t j = 0; j < lights.size(); ++j) body += fmt::format("    lights[{}] = {};\n", j, lightAt(j));
    body +=
        "    uint nd = brdf_push.seed & 255u;\n    uint np = (brdf_push.seed >> 8) & 255u;\n"
        "    uint ns = (brdf_push.seed >> 16) & 255u;\n";
    args = ", lights, nd, np, ns";
  } else {
    for (LightType t : {LightType::directional, LightType::point, LightType::spot}) {
      const int n = inc.shade.arrays[static_cast<size_t>(t)];
      if (n == 0) continue;
      const std::string array = std::string(name(t)) + "Lights";
      body += fmt::format("    brdf_Light {}[{}];\n", array, n);
      int k = 0;
      for (size_t j = 0; j < lights.size(); ++j)
        if (lights[j].type == t && !lights[j].source->fixed)
          body += fmt::format("    {}[{}] = {};\n", array, k++, lightAt(j));
      args += ", " + array;
    }
  }
  auto cvt = [&](const std::string& type, const std::string& x) {
    return glsl ? type + "(" + x + ")" : "(" + type + ")" + x;
  };
  const std::string call = "brdf_shade(" + cvt(r3, "brdf_input3(b)") + ", " + cvt(r3, "brdf_input3(b + 3u)") +
                           ", brdf_input3(b + 6u), " + cvt(r3, "brdf_input3(b + 9u)") + ", " +
                           cvt(r, "brdf_input(b + 12u)") + ", " + cvt(r, "brdf_input(b + 13u)") + ", " +
                           cvt(r3, "brdf_input3(b + 14u)") + args + ")";
  body += "    " + v3 + " c = " + cvt(v3, call) + ";\n";
  body += "    brdf_out[i * 3u] = c.x;\n    brdf_out[i * 3u + 1u] = c.y;\n    brdf_out[i * 3u + 2u] = c.z;\n";
  if (glsl)
    return head + decl +
           "\nvoid main()\n{\n    uint i = gl_GlobalInvocationID.x + brdf_push.base;\n    if (i >= brdf_push.count) return;\n" +
           body + "}\n";
  return head + decl +
         fmt::format("\n[numthreads({}, 1, 1)]\nvoid main(uint3 id : SV_DispatchThreadID)\n{{\n", kLocalSize) +
         "    uint i = id.x + brdf_push.base;\n    if (i >= brdf_push.count) return;\n" + body + "}\n";
}

backends::KernelSource buildSceneKernel(const Scene& scene, const SceneInclude& inc, const std::string& label,
                                        const std::vector<float>* table) {
  if (inc.lang == Language::wgsl || inc.lang == Language::glsl_es)
    throw UserError("scenes (brdf_shade) are not emitted in " + std::string(name(inc.lang)) +
                    " yet: use --lang glsl or hlsl");
  const std::string includeName = conformance::includeName(inc.lang, "brdf_shade");
  backends::KernelSource k;
  k.localSizeX = kLocalSize;
  k.usesFloat16 = inc.precision == Precision::fp16;
  k.label = label;
  CompileRequest req;
  req.lang = inc.lang;
  req.source = sceneKernelSource(scene, inc, includeName, table);
  req.label = label;
  req.includes[includeName] = inc.emitted.text;
  req.hlsl16BitTypes = inc.precision == Precision::fp16;  // fp32 HLSL as DXC compiles it by default
  k.spirv = compile(req).words;
  return k;
}

InstructionCounts sceneKernelCost(const Scene& scene, const SceneInclude& inc) {
  const std::string label = scene.path + (inc.specialized ? " (specialized)" : " (unspecialized)");
  return countInstructions(optimize(buildSceneKernel(scene, inc, label).spirv, label));
}

// ---- records -------------------------------------------------------------------------------
namespace {

using Vec = std::array<double, 3>;  // the scene's own vectors (model/scene types)
using V3 = ref::Vec3<double>;
V3 v3(const Vec& a) { return {a[0], a[1], a[2]}; }
Vec arr(const V3& a) { return {a.x, a.y, a.z}; }
// a times the reciprocal of its length (not normalize's quotient: the records' bits since they were first made)
V3 unit(const V3& a) { return a * (1.0 / ref::length(a)); }

// Unit vector at angle acos(cosTheta) from axis, azimuth phi.
Vec around(const Vec& axisArray, double cosTheta, double phi) {
  const V3 axis = v3(axisArray);
  const V3 helper = std::fabs(axis.x) < 0.9 ? V3{1, 0, 0} : V3{0, 1, 0};
  const V3 t = unit(ref::cross(axis, helper)), b = ref::cross(axis, t);
  const double sinTheta = std::sqrt(std::max(0.0, 1 - cosTheta * cosTheta));
  return arr(unit(axis * cosTheta + t * (sinTheta * std::cos(phi)) + b * (sinTheta * std::sin(phi))));
}

float f32(double v) { return static_cast<float>(v); }

}  // namespace

void setLight(const Scene& scene, float* record, size_t index, const LightValues& L) {
  const auto lights = orderedLights(scene);
  float* p = record + kSurfaceFloats + kLightFloats * index;
  for (int c = 0; c < 3; ++c) {
    p[c] = f32(L.positionOrDirection[c]);
    p[4 + c] = f32(L.color[c]);
    p[8 + c] = f32(L.direction[c]);
  }
  p[3] = static_cast<float>(static_cast<int>(lights[index].type));
  p[7] = f32(L.intensity);
  p[11] = f32(L.range);
  p[12] = f32(L.cosInner);
  p[13] = f32(L.cosOuter);
  p[14] = p[15] = 0;
}

std::vector<float> sceneRecords(const Scene& scene, Precision precision, uint64_t count, uint64_t seed) {
  const uint32_t S = sceneRecordFloats(scene);
  const auto lights = orderedLights(scene);
  const MaterialFacts& m = scene.material;
  std::vector<const SceneLight*> anchors;  // fixed positional lights a shading point sits near
  for (const auto& l : scene.lights)
    if (l.fixed && l.type != LightType::directional) anchors.push_back(&l);
  const ref::Format F = ref::formatOf(precision);

  std::vector<float> out(count * S, 0.0f);
  for (uint64_t i = 0; i < count; ++i) {
    uint64_t stream = 0;
    auto u = [&] { return vectors::uniform01(seed, i, stream++); };
    auto uniformIn = [&](double lo, double hi) { return lo + (hi - lo) * u(); };
    auto sphere = [&] { return around({0, 0, 1}, uniformIn(-1, 1), uniformIn(0, 2 * std::numbers::pi)); };
    float* rec = out.data() + i * S;

    const Vec n = sphere();
    const Vec v = around(n, uniformIn(0.05, 1.0), uniformIn(0, 2 * std::numbers::pi));  // a visible surface: n.v > 0
    Vec position{uniformIn(-4, 4), uniformIn(-4, 4), uniformIn(-4, 4)};
    if (!anchors.empty()) {
      const SceneLight& a = *anchors[std::min(anchors.size() - 1, static_cast<size_t>(u() * anchors.size()))];
      Vec dir = sphere();
      if (a.type == LightType::spot) {
        // Mostly inside the cone and across its edges, some outside.
        const double cosMax = std::max(-1.0, a.cosOuter - 0.3 * (1 - a.cosOuter) - 0.02);
        dir = around(a.direction, uniformIn(cosMax, 1.0), uniformIn(0, 2 * std::numbers::pi));
      }
      position = arr(v3(a.position) + v3(dir) * (a.range * uniformIn(0.02, 1.1)));
    }
    for (int c = 0; c < 3; ++c) {
      rec[c] = f32(n[c]);
      rec[3 + c] = f32(v[c]);
      rec[6 + c] = f32(position[c]);
      rec[9 + c] = m.diffuse ? f32(u()) : 0.0f;
    }
    rec[12] = f32(m.roughness.constant() ? m.roughness.min : uniformIn(m.roughness.min, m.roughness.max));
    rec[13] = f32(m.metalness ? *m.metalness : u());
    for (int c = 0; c < 3; ++c) rec[14 + c] = f32(m.f0 ? (*m.f0)[c] : u());

    for (size_t j = 0; j < lights.size(); ++j) {
      const SceneLight& s = *lights[j].source;
      LightValues L;
      if (s.fixed) {
        L.positionOrDirection = s.type == LightType::directional ? s.direction : s.position;
        L.color = s.color;
        L.intensity = s.intensity;
        L.direction = s.direction;
        L.range = s.range;
        L.cosInner = s.cosInner;
        L.cosOuter = s.cosOuter;
      } else {
        L.color = {u(), u(), u()};
        if (s.type == LightType::directional) {
          L.positionOrDirection = sphere();
          L.intensity = uniformIn(0, 8);
        } else {
          L.range = uniformIn(1, 10);
          const V3 offset = v3(sphere()) * (L.range * uniformIn(0.05, 1.2));
          L.positionOrDirection = arr(v3(position) + offset);
          L.intensity = uniformIn(0, 20);
          if (s.type == LightType::spot) {
            L.cosOuter = uniformIn(0.5, 0.98);
            L.cosInner = uniformIn(L.cosOuter, 1.0);
            // Aimed near the shading point: inside, across and outside the cone.
            L.direction =
                around(arr(unit(offset * -1.0)), uniformIn(L.cosOuter - 0.2, 1.0), uniformIn(0, 2 * std::numbers::pi));
          }
        }
      }
      setLight(scene, rec, j, L);
    }
    // The host stores the surface in the include's precision; position and lights stay 32-bit.
    if (F == ref::Format::fp16) {
      for (int k : {0, 1, 2, 3, 4, 5, 9, 10, 11, 12, 13, 14, 15, 16})
        rec[k] = static_cast<float>(ref::roundNearest(rec[k], F));
    }
  }
  return out;
}

std::vector<float> runScene(backends::Backend& backend, const Scene& scene, const SceneInclude& inc,
                            const std::vector<float>& records) {
  const uint32_t S = sceneRecordFloats(scene);
  const uint32_t count = static_cast<uint32_t>(records.size() / S);
  auto program = backend.load(buildSceneKernel(scene, inc, scene.path + (inc.specialized ? " (specialized)" : "")));
  std::vector<float> out(size_t(count) * 3);
  program->run(records, out, count, sceneSeed(scene));
  return out;
}

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
}  // namespace

SceneTiming timeScene(backends::Backend& backend, const Scene& scene, const SceneInclude& generic,
                      const SceneInclude& specialized, uint32_t invocations, int rounds, int repeats) {
  const std::vector<float> table = sceneRecords(scene, generic.precision, 1, 7);
  auto g = backend.load(buildSceneKernel(scene, generic, scene.path + " (timing)", &table));
  auto s = backend.load(buildSceneKernel(scene, specialized, scene.path + " (timing, specialized)", &table));
  SceneTiming t;
  const uint32_t seed = sceneSeed(scene);
  g->time(invocations, invocations * 3, 1, seed);  // warm up both
  s->time(invocations, invocations * 3, 1, seed);
  for (int r = 0; r < rounds; ++r) {
    for (double ns : g->time(invocations, invocations * 3, repeats, seed))
      if (ns > 0) t.generic.push_back(ns);
    for (double ns : s->time(invocations, invocations * 3, repeats, seed))
      if (ns > 0) t.specialized.push_back(ns);
  }
  t.genericMedian = median(t.generic);
  t.specializedMedian = median(t.specialized);
  return t;
}

SceneComparison compareScene(backends::Backend& backend, const Scene& scene, Language lang, Precision precision,
                             uint64_t vectors, uint64_t seed) {
  SceneComparison c;
  c.scene = scene.path;
  c.lang = std::string(name(lang));
  c.precision = std::string(name(precision));
  c.device = backend.device().name;
  const SceneInclude generic = emitScene(scene, lang, precision, false);
  const SceneInclude special = emitScene(scene, lang, precision, true);
  c.removed = special.removed;
  c.exact = special.exact();
  c.genericCost = sceneKernelCost(scene, generic);
  c.specializedCost = sceneKernelCost(scene, special);
  const auto records = sceneRecords(scene, precision, vectors, seed);
  const auto a = runScene(backend, scene, generic, records);
  const auto b = runScene(backend, scene, special, records);
  const uint32_t S = sceneRecordFloats(scene);
  c.vectors = vectors;
  for (uint64_t i = 0; i < vectors; ++i) {
    bool same = true;
    for (int k = 0; k < 3; ++k) {
      const float x = a[i * 3 + k], y = b[i * 3 + k];
      same = same && (x == y || (std::isnan(x) && std::isnan(y)));
    }
    c.identical += same;
    const auto jg = judgeScene(scene, generic.key, precision, &records[i * S], &a[i * 3]);
    const auto js = judgeScene(scene, special.key, precision, &records[i * S], &b[i * 3]);
    c.genericFail += jg.verdict == Verdict::fail;
    c.genericWarn += jg.verdict == Verdict::warn;
    c.specializedFail += js.verdict == Verdict::fail;
    c.specializedWarn += js.verdict == Verdict::warn;
    if (std::isfinite(js.relError)) c.maxRelError = std::max(c.maxRelError, js.relError);
  }
  c.timing = timeScene(backend, scene, generic, special);
  return c;
}

std::string formatSceneComparison(const SceneComparison& c) {
  std::string out = fmt::format("scene {} ({} {}) on {}\n\n", c.scene, c.lang, c.precision, c.device);
  out += fmt::format("{:<34} {:>16} {:>16}\n", "", "unspecialized", "specialized");
  auto row = [&](const std::string& what, const std::string& g, const std::string& s) {
    out += fmt::format("{:<34} {:>16} {:>16}\n", what, g, s);
  };
  row("SPIR-V instructions (spirv-opt -O)", std::to_string(c.genericCost.total),
      std::to_string(c.specializedCost.total));
  row("  arithmetic", std::to_string(c.genericCost.arithmetic), std::to_string(c.specializedCost.arithmetic));
  row("  transcendental", std::to_string(c.genericCost.transcendental),
      std::to_string(c.specializedCost.transcendental));
  row("  branch", std::to_string(c.genericCost.branch), std::to_string(c.specializedCost.branch));
  row(fmt::format("check, {} vectors: fail / warn", c.vectors), fmt::format("{} / {}", c.genericFail, c.genericWarn),
      fmt::format("{} / {}", c.specializedFail, c.specializedWarn));
  row("bit-identical to unspecialized", "-", fmt::format("{} / {}", c.identical, c.vectors));
  row("max rel. error vs the model", "-", fmt::format("{:.3g}", c.maxRelError));
  if (c.timing.generic.empty()) {
    row("run time (median)", "n/a", "n/a");
  } else {
    row("run time, 65536 points (median)", fmt::format("{:.1f} us", c.timing.genericMedian / 1e3),
        fmt::format("{:.1f} us", c.timing.specializedMedian / 1e3));
    row("speed-up", "", fmt::format("x{:.2f}", c.timing.genericMedian / c.timing.specializedMedian));
  }
  out += fmt::format("\nleft out or folded ({}):\n", c.exact ? "every removal exact" : "some constants folded");
  for (const auto& r : c.removed) out += fmt::format("  - {}: {}{}\n", r.part, r.reason, r.exact ? "" : " [folded]");
  return out;
}

// ---- the reference --------------------------------------------------------------------------
namespace {

template <class T>
ref::ShadeInputs<T> inputsOf(const float* rec) {
  auto v3 = [](const float* f) { return ref::Vec3<T>(T(f[0]), T(f[1]), T(f[2])); };
  ref::ShadeInputs<T> in;
  in.n = v3(rec);
  in.v = v3(rec + 3);
  for (int c = 0; c < 3; ++c) in.position[c] = rec[6 + c];
  in.albedo = v3(rec + 9);
  in.roughness = T(rec[12]);
  in.metalness = T(rec[13]);
  in.f0 = v3(rec + 14);
  return in;
}

std::vector<ref::LightRecord> lightsOf(const Scene& scene, const float* rec) {
  const auto lights = orderedLights(scene);
  std::vector<ref::LightRecord> out(lights.size());
  for (size_t j = 0; j < lights.size(); ++j) {
    const float* p = rec + kSurfaceFloats + kLightFloats * j;
    ref::LightRecord& L = out[j];
    L.type = static_cast<int>(lights[j].type);
    for (int c = 0; c < 3; ++c) {
      L.positionOrDirection[c] = p[c];
      L.color[c] = p[4 + c];
      L.direction[c] = p[8 + c];
    }
    L.intensity = p[7];
    L.range = p[11];
    L.cosInner = p[12];
    L.cosOuter = p[13];
  }
  return out;
}

template <ref::Format F>
std::array<ref::Interval<F>, 3> intervalOf(const TermPlan& plan, const VariantKey& key, const float* rec,
                                           const std::vector<ref::LightRecord>& lights) {
  const auto v = ref::brdf_shade(plan, key, inputsOf<ref::Interval<F>>(rec), lights);
  return {v.x, v.y, v.z};
}

template <ref::Format F>
SceneJudgement judgeIn(const Scene& scene, const VariantKey& key, const float* rec, const float d[3]) {
  const TermPlan plan = planFor(key);
  const auto lights = lightsOf(scene, rec);
  SceneJudgement j;
  const auto model = ref::brdf_shade(plan, key, inputsOf<double>(rec), lights);
  j.reference = {model.x, model.y, model.z};
  auto iv = intervalOf<F>(plan, key, rec, lights);
  double mag = 0;
  bool inside = true;
  for (int c = 0; c < 3; ++c) {
    j.lo[c] = iv[c].lo;
    j.hi[c] = iv[c].hi;
    if (!std::isfinite(j.reference[c])) j.modelNonFinite = true;
    if (!std::isfinite(d[c])) j.deviceNonFinite = true;
    mag = std::fmax(mag, std::fabs(j.reference[c]));
    inside = inside && iv[c].contains(d[c]);
  }
  for (int c = 0; c < 3; ++c)
    j.relError = std::fmax(j.relError, std::fabs(d[c] - j.reference[c]) / std::fmax(mag, ref::traits(F).minNormal()));
  if (inside) return j;
  ref::LoosenessScope loose(warnLooseness(F));
  iv = intervalOf<F>(plan, key, rec, lights);
  bool loosely = true;
  for (int c = 0; c < 3; ++c) loosely = loosely && iv[c].contains(d[c]);
  j.verdict = loosely ? Verdict::warn : Verdict::fail;
  return j;
}

}  // namespace

SceneJudgement judgeScene(const Scene& scene, const VariantKey& key, Precision precision, const float* rec,
                          const float device[3]) {
  return precision == Precision::fp16 ? judgeIn<ref::Format::fp16>(scene, key, rec, device)
                                      : judgeIn<ref::Format::fp32>(scene, key, rec, device);
}

}  // namespace brdfgen::conformance
