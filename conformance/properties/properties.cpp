#include "conformance/properties/properties.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <span>

#include "conformance/judge/verdict.h"
#include "conformance/parallel.h"
#include "conformance/properties/quadrature.h"
#include "conformance/properties/term_probe.h"
#include "conformance/vectors/vectors.h"
#include "gen/emitter.h"
#include "model/brdf_direct.h"
#include "model/error.h"
#include "model/terms.h"

namespace brdfgen::conformance {
namespace {

using Exact = ref::Inputs<double>;
using V3 = std::array<double, 3>;

// Grid sizes: nodes in xi (polar) x u (azimuth). The half-grid of the quadrature estimate
// halves both. The azimuth is smooth and periodic except where max(0, v.h) has its kink.
constexpr int kTermsN = 512, kTermsM = 64;    // D's nodes, shared by normalization and furnace
constexpr int kAlbedoN = 256, kAlbedoM = 64;  // E(v)'s nodes, one set per (roughness, mu)

Exact exactInput(const V3& n, const V3& v, const V3& l, double roughness, double metalness, double f0, double albedo) {
  Exact in;
  in.n = {n[0], n[1], n[2]};
  in.v = {v[0], v[1], v[2]};
  in.l = {l[0], l[1], l[2]};
  in.albedo = {albedo, albedo, albedo};
  in.roughness = roughness;
  in.metalness = metalness;
  in.f0 = {f0, f0, f0};
  return in;
}

vectors::BrdfInput toDevice(const Exact& e, ref::Format format) {
  vectors::BrdfInput d{};
  auto put = [](float* out, const ref::Vec3<double>& x) {
    out[0] = float(x.x), out[1] = float(x.y), out[2] = float(x.z);
  };
  put(d.n, e.n), put(d.v, e.v), put(d.l, e.l), put(d.albedo, e.albedo), put(d.f0, e.f0);
  d.roughness = float(e.roughness);
  d.metalness = float(e.metalness);
  return roundInput(d, format);
}

double allowance(const Judgement& j, int c) { return std::fmax(j.hi[c] - j.reference[c], j.reference[c] - j.lo[c]); }

// One include loaded on the device, run without judging.
class DeviceEval {
 public:
  DeviceEval(const std::string& include, const PropertyTarget& t, backends::Backend& b, const std::string& what,
             const IncludeOrigin* origin = nullptr) {
    const std::string label =
        fmt::format("{} {} ({}, {})", t.label.empty() ? "variant" : t.label, what, name(t.lang), name(t.precision));
    program_ = b.load(buildCheckKernel(include, t.lang, t.precision, t.api, label, origin));
  }
  std::vector<float> operator()(std::span<const vectors::BrdfInput> in) {
    std::vector<float> out(in.size() * vectors::kOutputFloats);
    constexpr size_t kChunk = 1 << 16;
    for (size_t at = 0; at < in.size(); at += kChunk) {
      const size_t n = std::min(kChunk, in.size() - at);
      program_->run(std::span<const float>(&in[at].n[0], n * vectors::kInputFloats),
                    std::span<float>(out).subspan(at * vectors::kOutputFloats, n * vectors::kOutputFloats),
                    static_cast<uint32_t>(n));
    }
    return out;
  }

 private:
  std::unique_ptr<backends::Program> program_;
};

// Inputs evaluated three ways: on the device, by the reference at the rounded inputs
// (with the allowed interval), and by the reference at the exact ones.
struct Evaluated {
  std::vector<float> device;
  std::vector<Judgement> judged;
  std::vector<V3> exact;
};

// Sum of factor_i x value_i in every view, for one output channel.
struct Sums {
  double device = 0, model = 0, exact = 0, allowance = 0;
  uint64_t outside = 0, nonFinite = 0;
};

Sums integrate(const Evaluated& e, int c, const std::vector<double>& factor) {
  Sums s;
  for (size_t i = 0; i < factor.size(); ++i) {
    const Judgement& j = e.judged[i];
    const double d = e.device[i * 3 + c];
    if (!std::isfinite(d)) ++s.nonFinite;
    if (!(d >= j.lo[c] && d <= j.hi[c])) ++s.outside;
    s.device += factor[i] * d;
    s.model += factor[i] * j.reference[c];
    s.exact += factor[i] * e.exact[i][c];
    s.allowance += std::fabs(factor[i]) * allowance(j, c);
  }
  return s;
}

// The integral's parts from its sums; `coarse` is the model's half-grid value.
IntegralCheck integralOf(std::string property, std::string at, double expected, bool upperBound, const Sums& s,
                         double coarse, size_t samples) {
  IntegralCheck c;
  c.property = std::move(property);
  c.at = std::move(at);
  c.expected = expected;
  c.upperBound = upperBound;
  c.device = s.device;
  c.model = s.model;
  c.quadrature = std::fabs(s.exact - coarse);
  c.inputRounding = std::fabs(s.model - s.exact);
  c.implementation = s.allowance;
  c.samples = samples;
  c.outsideInterval = s.outside;
  c.deviceNonFinite = s.nonFinite;
  return c;
}

}  // namespace

struct PropertyRun::State {
  PropertyTarget target;
  backends::Backend* backend;
  VariantKey key;  // resolved for the precision
  TermPlan plan;
  ref::Format format;
  std::unique_ptr<DeviceEval> direct, terms;
  struct TermSamples {
    double alpha;
    std::vector<HalfVectorNode> nodes;
    Evaluated values;
  };
  std::map<double, TermSamples> termSamples;  // by roughness

  DeviceEval& directEval() {
    if (!direct)
      direct = std::make_unique<DeviceEval>(
          target.includeText.empty() ? emitInclude(key, {target.lang, target.precision, target.label}).text
                                     : target.includeText,
          target, *backend, "brdf_direct",
          target.includeText.empty() || !target.includeOrigin ? nullptr : &*target.includeOrigin);
    return *direct;
  }
  DeviceEval& termsEval() {
    if (!target.hasProbe)
      throw UserError("D normalization and the weak furnace need the term probe of an emitted include");
    if (!terms)
      terms = std::make_unique<DeviceEval>(
          target.probeText.empty() ? termProbeInclude(key, target.lang, target.precision) : target.probeText, target,
          *backend, "term probe");
    return *terms;
  }

  // Through the device and both references; `probe` selects the term probe.
  Evaluated evaluate(const std::vector<Exact>& inputs, bool probe) {
    std::vector<vectors::BrdfInput> dev(inputs.size());
    for (size_t i = 0; i < inputs.size(); ++i) dev[i] = toDevice(inputs[i], format);
    Evaluated e;
    e.device = probe ? termsEval()(dev) : directEval()(dev);
    e.judged.resize(inputs.size());
    e.exact.resize(inputs.size());
    // in blocks, judged several at a time (judgeBatch, judgeTermsBatch: judge()'s judgements)
    constexpr size_t kBlock = 64;
    parallelFor((inputs.size() + kBlock - 1) / kBlock, [&](size_t b) {
      const size_t first = b * kBlock, count = std::min(kBlock, inputs.size() - first);
      const auto block = std::span<const vectors::BrdfInput>(dev).subspan(first, count);
      if (probe)
        judgeTermsBatch(plan, key, format, block, &e.device[first * 3], 3, &e.judged[first]);
      else
        judgeBatch(plan, key, format, block, &e.device[first * 3], 3, &e.judged[first]);
      for (size_t i = first; i < first + count; ++i) {
        const auto x = probe ? ref::brdf_terms(plan, key, inputs[i]) : ref::brdf_direct(plan, key, inputs[i]);
        e.exact[i] = {x.x, x.y, x.z};
      }
    });
    return e;
  }

  // The alpha the variant's D sees at this roughness (after clamp and remap), for the nodes.
  double alphaAt(double roughness) {
    const auto L = ref::brdf_locals(plan, key, exactInput({0, 0, 1}, {0, 0, 1}, {0, 0, 1}, roughness, 0, 0, 0));
    const double alpha = L.a2 > 0 ? std::sqrt(L.a2) : L.alpha;
    return std::clamp(alpha, 1e-3, 1.0);
  }

  // D at retro-reflection v = l = h, so the shader's own h = normalize(v + l) is h.
  static Exact termInput(const V3& h, double roughness) { return exactInput({0, 0, 1}, h, h, roughness, 0, 0.04, 0); }

  TermSamples& samplesAt(double roughness) {
    auto it = termSamples.find(roughness);
    if (it != termSamples.end()) return it->second;
    TermSamples t;
    t.alpha = alphaAt(roughness);
    t.nodes = ggxNodes(t.alpha, kTermsN, kTermsM);
    std::vector<Exact> in;
    in.reserve(t.nodes.size());
    for (const auto& node : t.nodes) in.push_back(termInput(node.h, roughness));
    t.values = evaluate(in, /*probe=*/true);
    return termSamples.emplace(roughness, std::move(t)).first->second;
  }

  // The model's D-integral sum(weight g(h) D(h)) at exact inputs over the half grid.
  template <class G>
  double coarseD(double roughness, double alpha, G g) {
    double q = 0;
    for (const auto& node : ggxNodes(alpha, kTermsN / 2, kTermsM / 2))
      q += node.weight * g(node.h) * ref::brdf_terms(plan, key, termInput(node.h, roughness)).x;
    return q;
  }
};

PropertyRun::PropertyRun(PropertyTarget target, backends::Backend& backend) : s_(std::make_unique<State>()) {
  s_->target = std::move(target);
  s_->backend = &backend;
  if (s_->target.api == Api::cpu) throw UserError("properties run on a device: use --backend vulkan or opengl");
  s_->key = resolvedFor(s_->target.key, s_->target.precision);
  s_->plan = planFor(s_->key);
  s_->format = ref::formatOf(s_->target.precision);
}
PropertyRun::~PropertyRun() = default;
const PropertyTarget& PropertyRun::target() const { return s_->target; }

IntegralCheck PropertyRun::normalizationOfD(double roughness) {
  auto& t = s_->samplesAt(roughness);
  std::vector<double> factor;
  for (const auto& node : t.nodes) factor.push_back(node.weight * node.h[2]);
  const Sums s = integrate(t.values, 0, factor);
  return integralOf("D normalization", fmt::format("roughness {}", roughness), 1, false, s,
                    s_->coarseD(roughness, t.alpha, [](const V3& h) { return h[2]; }), factor.size());
}

IntegralCheck PropertyRun::weakWhiteFurnace(double roughness, double mu) {
  auto& t = s_->samplesAt(roughness);
  const V3 v = {std::sqrt(1 - mu * mu), 0, mu};
  auto cosine = [&](const V3& h) { return std::fmax(0.0, v[0] * h[0] + v[1] * h[1] + v[2] * h[2]); };
  std::vector<double> factor;
  for (const auto& node : t.nodes) factor.push_back(node.weight * cosine(node.h));
  const Sums s = integrate(t.values, 0, factor);

  // G1(v) = G(n.v, n.l = 1) for every Smith form (G1(1) = 1); the V forms give G / (4 n.v n.l).
  const Evaluated g = s_->evaluate({exactInput({0, 0, 1}, v, {0, 0, 1}, roughness, 0, 0.04, 0)}, true);
  const bool isV = !s_->plan.has(Slot::G);
  const double scaleExact = isV ? 4 * mu : 1, scaleDevice = isV ? 4 * double(float(mu)) : 1;
  const double g1Device = g.device[1] * scaleDevice, g1Model = g.judged[0].reference[1] * scaleDevice;
  const double g1Exact = g.exact[0][1] * scaleExact, g1Allowance = allowance(g.judged[0], 1) * scaleDevice;

  IntegralCheck c;
  c.property = "weak white furnace";
  c.at = fmt::format("roughness {}, n.v {}", roughness, mu);
  c.expected = mu;
  c.device = g1Device * s.device;
  c.model = g1Model * s.model;
  c.quadrature = std::fabs(g1Exact * (s.exact - s_->coarseD(roughness, t.alpha, cosine)));
  c.inputRounding = std::fabs(c.model - g1Exact * s.exact);
  c.implementation = g1Allowance * std::fabs(s.device) + std::fabs(g1Model) * s.allowance;
  c.samples = factor.size() + 1;
  c.outsideInterval = s.outside + !(g.device[1] >= g.judged[0].lo[1] && g.device[1] <= g.judged[0].hi[1]);
  c.deviceNonFinite = s.nonFinite + !std::isfinite(g.device[1]);
  return c;
}

IntegralCheck PropertyRun::directionalAlbedo(double roughness, double mu) {
  const V3 v = {std::sqrt(1 - mu * mu), 0, mu};
  const double alpha = s_->alphaAt(roughness);
  // E(v) = integral of f_r (n.l) dw_l over l = reflect(-v, h); dw_l = 4 (v.h) dw_h. Half-vectors
  // with v.h <= 0 or l under the horizon contribute nothing and are not evaluated.
  auto nodesAndInputs = [&](int n, int m, std::vector<double>& factor, std::vector<Exact>& in) {
    for (const auto& node : ggxNodes(alpha, n, m)) {
      const V3& h = node.h;
      const double vh = v[0] * h[0] + v[1] * h[1] + v[2] * h[2];
      const V3 l = {2 * vh * h[0] - v[0], 2 * vh * h[1] - v[1], 2 * vh * h[2] - v[2]};
      if (vh <= 0 || l[2] <= 0) continue;
      factor.push_back(node.weight * 4 * vh);
      in.push_back(exactInput({0, 0, 1}, v, l, roughness, 1, 1, 0));
    }
  };
  std::vector<double> factor, coarseFactor;
  std::vector<Exact> in, coarseIn;
  nodesAndInputs(kAlbedoN, kAlbedoM, factor, in);
  nodesAndInputs(kAlbedoN / 2, kAlbedoM / 2, coarseFactor, coarseIn);
  const Sums s = integrate(s_->evaluate(in, false), 0, factor);
  double coarse = 0;
  for (size_t i = 0; i < coarseIn.size(); ++i)
    coarse += coarseFactor[i] * ref::brdf_direct(s_->plan, s_->key, coarseIn[i]).x;

  return integralOf("directional albedo (F = 1)", fmt::format("roughness {}, n.v {}", roughness, mu), 1, true, s,
                    coarse, factor.size());
}

namespace {
// The pair with every direction normalized in double: the model's own reciprocity is then
// free of the fp32 inputs' rounding.
Exact normalizedExact(const vectors::BrdfInput& in) {
  auto unit = [](const float* f) {
    const double x = f[0], y = f[1], z = f[2], len = std::sqrt(x * x + y * y + z * z);
    return V3{x / len, y / len, z / len};
  };
  return exactInput(unit(in.n), unit(in.v), unit(in.l), in.roughness, in.metalness, 0, 0);
}
}  // namespace

CountCheck PropertyRun::reciprocity(uint64_t pairs, uint64_t seed) {
  const auto& random = vectors::findCategory("random");
  std::vector<vectors::BrdfInput> in(2 * pairs);
  for (uint64_t i = 0; i < pairs; ++i) {
    in[i] = roundInput(random.make(seed, i), s_->format);
    in[pairs + i] = in[i];
    std::swap(in[pairs + i].v, in[pairs + i].l);
  }
  const std::vector<float> out = s_->directEval()(in);
  CountCheck c;
  c.property = "reciprocity";
  c.at = fmt::format("{} random pairs", pairs);  // those with n.v, n.l >= 1e-3
  auto cosine = [](const float* a, const float* b) {
    return double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
  };
  // the pairs' vectors with n.v, n.l >= 1e-3, judged several at a time (judgeBatch)
  std::vector<Judgement> judged(2 * pairs);
  std::vector<size_t> used;
  for (size_t i = 0; i < 2 * pairs; ++i)
    if (cosine(in[i].n, in[i].l) >= 1e-3 && cosine(in[i].n, in[i].v) >= 1e-3) used.push_back(i);
  std::vector<vectors::BrdfInput> usedIn(used.size());
  std::vector<float> usedOut(3 * used.size());
  std::vector<Judgement> usedJudged(used.size());
  for (size_t k = 0; k < used.size(); ++k) {
    usedIn[k] = in[used[k]];
    for (int c = 0; c < 3; ++c) usedOut[3 * k + c] = out[3 * used[k] + c];
  }
  constexpr size_t kBlock = 64;
  parallelFor((used.size() + kBlock - 1) / kBlock, [&](size_t b) {
    const size_t first = b * kBlock, count = std::min(kBlock, used.size() - first);
    judgeBatch(s_->plan, s_->key, s_->format, std::span<const vectors::BrdfInput>(usedIn).subspan(first, count),
               &usedOut[first * 3], 3, &usedJudged[first]);
  });
  for (size_t k = 0; k < used.size(); ++k) judged[used[k]] = usedJudged[k];
  for (uint64_t i = 0; i < pairs; ++i) {
    const auto& a = in[i];
    const double cl = cosine(a.n, a.l), cv = cosine(a.n, a.v);
    if (cl < 1e-3 || cv < 1e-3) continue;
    ++c.samples;
    // The model, exactly: f(v, l) against f(l, v) with albedo and f0 as the vector has them.
    Exact e = normalizedExact(a);
    e.albedo = {a.albedo[0], a.albedo[1], a.albedo[2]};
    e.f0 = {a.f0[0], a.f0[1], a.f0[2]};
    Exact swapped = e;
    std::swap(swapped.v, swapped.l);
    const auto fe = ref::brdf_direct(s_->plan, s_->key, e), fs = ref::brdf_direct(s_->plan, s_->key, swapped);
    const double el = ref::dot(e.n, e.l), ev = ref::dot(e.n, e.v);
    for (const auto& [x, y] : {std::pair{fe.x, fs.x}, std::pair{fe.y, fs.y}, std::pair{fe.z, fs.z}}) {
      const double scale = std::fmax(std::fabs(x / el), std::fabs(y / ev));
      if (scale > 1e-30) c.modelAsymmetry = std::fmax(c.modelAsymmetry, std::fabs(x / el - y / ev) / scale);
    }
    // The device: f(v, l) and f(l, v) as far apart as the precision table lets a device
    // stray around the model at the inputs it saw, plus the model's own asymmetry there
    // (from their rounding), scaled to the device's values.
    const float* da = &out[i * 3];
    const float* db = &out[(pairs + i) * 3];
    const Judgement& ja = judged[i];
    const Judgement& jb = judged[pairs + i];
    bool violated = false, nonFinite = false;
    for (int ch = 0; ch < 3; ++ch) {
      const double fa = da[ch] / cl, fb = db[ch] / cv;
      if (!std::isfinite(fa) || !std::isfinite(fb)) {
        nonFinite = true;
        violated = violated || ja.verdict == Verdict::fail || jb.verdict == Verdict::fail;
        continue;
      }
      const double ra = ja.reference[ch] / cl, rb = jb.reference[ch] / cv;
      double allowed = allowance(ja, ch) / cl + allowance(jb, ch) / cv + std::fabs(ra - rb);
      // Relative to the values: an include that computes another formula (so its values sit
      // outside check's intervals) is still judged on its own symmetry, at its own scale.
      const double modelScale = std::fmax(std::fabs(ra), std::fabs(rb));
      if (modelScale > 0) allowed *= std::fmax(std::fabs(fa), std::fabs(fb)) / modelScale;
      const double residual = std::fabs(fa - fb);
      if (allowed > 0) c.worst = std::fmax(c.worst, residual / allowed);
      violated = violated || residual > allowed;
    }
    c.deviceNonFinite += nonFinite;
    c.violations += violated;
  }
  c.modelHolds = c.modelAsymmetry <= kModelReciprocity;
  return c;
}

CountCheck PropertyRun::nonNegativity(uint64_t count, uint64_t seed) {
  const auto& random = vectors::findCategory("random");
  std::vector<vectors::BrdfInput> in(count);
  for (uint64_t i = 0; i < count; ++i) in[i] = roundInput(random.make(seed, i), s_->format);
  const std::vector<float> out = s_->directEval()(in);
  CountCheck c;
  c.property = "non-negativity";
  c.at = fmt::format("{} random vectors", count);
  c.samples = count;
  for (uint64_t i = 0; i < count; ++i) {
    const float* d = &out[i * 3];
    const bool finite = std::isfinite(d[0]) && std::isfinite(d[1]) && std::isfinite(d[2]);
    if (finite && d[0] >= 0 && d[1] >= 0 && d[2] >= 0) continue;
    const Judgement j = judge(s_->plan, s_->key, s_->format, in[i], d);
    for (int ch = 0; ch < 3; ++ch)
      if (j.reference[ch] < 0) c.modelHolds = false;
    if (!finite) {
      // Overflow or NaN: the check counts it; here it breaks the property only where the
      // precision table forbids it (fp16's D overflows at small roughness, and may).
      ++c.deviceNonFinite;
      c.unstable += std::isfinite(j.reference[0]) && std::isfinite(j.reference[1]) && std::isfinite(j.reference[2]);
      c.violations += j.verdict == Verdict::fail;
      continue;
    }
    bool admitted = true;
    for (int ch = 0; ch < 3; ++ch)
      if (d[ch] < 0 && !(j.lo[ch] < 0)) admitted = false;
    (admitted ? c.admitted : c.violations) += 1;
  }
  return c;
}

std::vector<PropertyRow> measureProperties(PropertyRun& run, const PropertyPoints& p) {
  const Claims claims = claimsOf(run.target().key);
  std::vector<PropertyRow> rows;
  auto count = [&](const char* property, const Claim& claim, CountCheck c) {
    PropertyRow r;
    r.property = property;
    r.claim = claim;
    r.count = std::move(c);
    rows.push_back(std::move(r));
  };
  auto integral = [&](const char* property, const Claim& claim, IntegralCheck c) {
    PropertyRow r;
    r.property = property;
    r.claim = claim;
    r.isIntegral = true;
    r.integral = std::move(c);
    rows.push_back(std::move(r));
  };
  count("non-negativity", claims.nonNegative, run.nonNegativity(p.vectors, p.seed));
  count("reciprocity", claims.reciprocal, run.reciprocity(p.vectors, p.seed));
  if (run.target().hasProbe) {
    for (double r : p.roughness) integral("D normalization", claims.normalizedD, run.normalizationOfD(r));
    for (double r : p.roughness)
      for (double mu : p.mu) integral("weak white furnace", claims.weakFurnace, run.weakWhiteFurnace(r, mu));
  }
  for (double r : p.roughness)
    for (double mu : p.mu) integral("directional albedo", claims.energyBounded, run.directionalAlbedo(r, mu));
  return rows;
}

}  // namespace brdfgen::conformance
