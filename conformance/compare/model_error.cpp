#include "conformance/compare/model_error.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "conformance/compare/ground_truth.h"
#include "conformance/judge/verdict.h"
#include "conformance/parallel.h"
#include "model/terms.h"

namespace brdfgen::compare {
namespace {

using conformance::parallelFor;

bool finite(const RGB& x) { return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]); }
bool negative(const RGB& x) { return x[0] < 0 || x[1] < 0 || x[2] < 0; }

RGB toRGB(const gt::RGB& x) {
  return {static_cast<double>(x[0]), static_cast<double>(x[1]), static_cast<double>(x[2])};
}

vectors::BrdfInput withAlbedo(vectors::BrdfInput in, float albedo) {
  in.albedo[0] = in.albedo[1] = in.albedo[2] = albedo;
  return in;
}

// Tallies per-vector errors into max / mean / 99th percentile (nearest rank).
struct Accumulator {
  ErrorStats stats;
  std::vector<double> errors;
  void add(const RGB& x, const RGB& truth) {
    ++stats.vectors;
    if (!finite(truth)) {
      ++stats.truthSingular;
      return;
    }
    if (!finite(x)) {
      ++stats.nonFinite;
      return;
    }
    if (negative(x)) ++stats.negative;
    errors.push_back(relativeError(x, truth));
    for (int c = 0; c < 3; ++c) stats.maxAbs = std::max(stats.maxAbs, std::fabs(x[c] - truth[c]));
  }
  ErrorStats finish() {
    ErrorStats s = stats;
    s.measured = errors.size();
    if (errors.empty()) return s;
    double sum = 0;
    for (double e : errors) {
      sum += e;
      s.max = std::max(s.max, e);
    }
    s.mean = sum / static_cast<double>(errors.size());
    const size_t rank = static_cast<size_t>(std::ceil(0.99 * static_cast<double>(errors.size()))) - 1;
    std::nth_element(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(rank), errors.end());
    s.p99 = errors[rank];
    return s;
  }
};

void merge(ErrorStats& into, const ErrorStats& s, std::vector<double>& allErrors, const std::vector<double>& errors) {
  into.vectors += s.vectors;
  into.nonFinite += s.nonFinite;
  into.negative += s.negative;
  into.truthSingular += s.truthSingular;
  into.maxAbs = std::max(into.maxAbs, s.maxAbs);
  allErrors.insert(allErrors.end(), errors.begin(), errors.end());
}

}  // namespace

Model referenceModel(const VariantKey& key) {
  auto plan = std::make_shared<TermPlan>(planFor(key));
  return [plan, key](const vectors::BrdfInput& in) { return conformance::referenceValue(*plan, key, in); };
}

double relativeError(const RGB& x, const RGB& truth) {
  const double mag = std::max({std::fabs(truth[0]), std::fabs(truth[1]), std::fabs(truth[2]), kErrorFloor});
  double e = 0;
  for (int c = 0; c < 3; ++c) e = std::max(e, std::fabs(x[c] - truth[c]) / mag);
  return e;
}

const ErrorStats& ModelError::headline(const std::vector<ErrorStats>& stats) {
  for (const ErrorStats& s : stats)
    if (s.category == kWorkflow) return s;
  return stats.back();
}

// ---- The truth table ---------------------------------------------------------------------

TruthTable::TruthTable(const vectors::Selection& selection, ref::Format format, const Progress& progress)
    : selection_(selection) {
  vectors::VectorStream stream(selection);
  records_.resize(stream.total());
  category_.resize(stream.total());
  size_t n = 0;
  while (size_t got = stream.next(std::span(records_).subspan(n), std::span(category_).subspan(n))) n += got;
  // The metalness-workflow copy of the random vectors, tagged one past the last category.
  size_t random = SIZE_MAX;
  for (size_t c = 0; c < vectors::categories().size(); ++c)
    if (vectors::categories()[c].name == "random") random = c;
  const auto workflow = static_cast<uint8_t>(vectors::categories().size());
  for (size_t i = 0; i < n; ++i) {
    if (category_[i] != random) continue;
    vectors::BrdfInput in = records_[i];
    in.metalness = in.metalness < 0.5f ? 0.0f : 1.0f;
    for (int c = 0; c < 3; ++c) in.f0[c] = in.metalness == 1.0f ? in.albedo[c] : 0.04f;
    records_.push_back(in);
    category_.push_back(workflow);
  }
  evaluate(format, progress);
}

TruthTable::TruthTable(std::vector<vectors::BrdfInput> records, std::vector<uint8_t> category,
                       std::vector<size_t> categories, ref::Format format)
    : records_(std::move(records)), category_(std::move(category)) {
  selection_.categories = std::move(categories);
  selection_.randomCount = 0;
  evaluate(format, {});
}

void TruthTable::evaluate(ref::Format format, const Progress& progress) {
  const size_t n = records_.size();
  for (auto& r : records_) r = conformance::roundInput(r, format);
  specular_.resize(n);
  total_.resize(n);
  constexpr size_t kBlock = 4096;
  const size_t blocks = (n + kBlock - 1) / kBlock;
  for (size_t b = 0; b < blocks; ++b) {
    const size_t first = b * kBlock, count = std::min(kBlock, n - first);
    parallelFor(count, [&](size_t i) {
      const gt::Radiance r = gt::evaluate(records_[first + i]);
      specular_[first + i] = toRGB(r.specular);
      total_[first + i] = toRGB(r.total());
    });
    if (progress) progress(first + count, n);
  }
}

ModelError measureModelError(const Model& model, const TruthTable& truth) {
  const size_t n = truth.records_.size();
  std::vector<RGB> total(n), specular(n);
  parallelFor(n, [&](size_t i) {
    total[i] = model(truth.records_[i]);
    specular[i] = model(withAlbedo(truth.records_[i], 0.0f));
  });
  const auto& cats = vectors::categories();
  std::vector<Accumulator> t(cats.size() + 1), s(cats.size() + 1);  // + kWorkflow
  for (size_t i = 0; i < n; ++i) {
    t[truth.category_[i]].add(total[i], truth.total_[i]);
    s[truth.category_[i]].add(specular[i], truth.specular_[i]);
  }
  ModelError out;
  auto collect = [&](std::vector<Accumulator>& acc, std::vector<ErrorStats>& into) {
    Accumulator all;
    all.stats.category = "all";
    for (size_t c : truth.selection_.categories) {
      acc[c].stats.category = std::string(cats[c].name);
      into.push_back(acc[c].finish());
      merge(all.stats, into.back(), all.errors, acc[c].errors);
    }
    if (acc[cats.size()].stats.vectors) {
      acc[cats.size()].stats.category = kWorkflow;
      into.push_back(acc[cats.size()].finish());
    }
    into.push_back(all.finish());
  };
  collect(t, out.total);
  collect(s, out.specular);
  return out;
}

// ---- Findings ----------------------------------------------------------------------------

namespace {

vectors::BrdfInput record(gt::RGB n, gt::RGB v, gt::RGB l, float albedo, float roughness, float metalness, float f0) {
  vectors::BrdfInput in{};
  for (int c = 0; c < 3; ++c) {
    in.n[c] = static_cast<float>(n[c]);
    in.v[c] = static_cast<float>(v[c]);
    in.l[c] = static_cast<float>(l[c]);
    in.albedo[c] = albedo;
    in.f0[c] = f0;
  }
  in.roughness = roughness;
  in.metalness = metalness;
  return in;
}

double lobeRatio(double x, double truth) { return truth != 0 ? x / truth : std::nan(""); }

bool near(double x, double target, double tolerance = 0.02) { return std::fabs(x / target - 1) <= tolerance; }

}  // namespace

Findings findingsOf(const Model& model, const VariantKey* key) {
  Findings f;
  const gt::RGB up{0, 0, 1};
  {  // diffuse: the response to albedo at normal incidence, F = 0 (f0 = 0)
    const auto lit = record(up, up, up, 1.0f, 0.5f, 0.0f, 0.0f), dark = withAlbedo(lit, 0.0f);
    const double lobe = model(lit)[1] - model(dark)[1];
    f.diffuseScale = lobeRatio(lobe, static_cast<double>(gt::evaluate(lit).diffuse[1]));
  }
  {  // specular: roughness 1 (alpha = 1 under any remapping), F = 1
    const auto in = record(up, up, up, 0.0f, 1.0f, 1.0f, 1.0f);
    f.specularScale = lobeRatio(model(in)[1], static_cast<double>(gt::evaluate(in).specular[1]));
  }
  {  // reciprocity: swap v and l in the plane of incidence, compare f = radiance / n.l
    const double cv = 0.25, cl = 0.9;
    const gt::RGB v{std::sqrt(1 - cv * cv), 0, cv}, l{-std::sqrt(1 - cl * cl), 0, cl};
    const auto spec = [&](const gt::RGB& a, const gt::RGB& b) {
      return model(record(up, a, b, 0.0f, 0.5f, 1.0f, 1.0f))[1];
    };
    const auto diffuse = [&](const gt::RGB& a, const gt::RGB& b) {
      const auto lit = record(up, a, b, 1.0f, 0.5f, 0.0f, 0.0f);
      return model(lit)[1] - model(withAlbedo(lit, 0.0f))[1];
    };
    f.specularReciprocity = (spec(v, l) / cl) / (spec(l, v) / cv);
    f.diffuseReciprocity = (diffuse(v, l) / cl) / (diffuse(l, v) / cv);
  }

  // Units are a factor of pi or none; a few percent either way is the variant's own diffuse
  // shape or balance (glTF's fixed dielectric f0 = 0.04, Oren-Nayar's A), named separately.
  const std::string diffuseAxes =
      key ? fmt::format(" (diffuse={}, split={})", (*key)[Axis::diffuse].value, (*key)[Axis::split].value) : "";
  if (f.diffuseScale == 0) {
    f.units = "no diffuse lobe";
  } else if (near(f.diffuseScale, 1.0, 0.1)) {
    f.units = "radiometric: Lambert is albedo/pi, diffuse and specular in the same units";
    if (!near(f.diffuseScale, 1.0, 0.005))
      f.notes.push_back(
          fmt::format("the diffuse lobe is {:.4g}x the ground truth's at v = l = n with f0 = 0: its "
                      "own shape or balance{}, not a light unit",
                      f.diffuseScale, diffuseAxes));
  } else if (near(f.diffuseScale, M_PI, 0.1)) {
    f.units =
        fmt::format("no 1/pi on Lambert: diffuse is pi x brighter relative to the specular (x{:.4g})", f.diffuseScale);
    f.notes.push_back(fmt::format(
        "light units: the diffuse lobe is {:.4g}x Lambert's albedo/pi (v = l = n, F = 0){}; the report keeps it "
        "in the model error instead of rescaling it away",
        f.diffuseScale, diffuseAxes));
  } else {
    f.units = fmt::format("diffuse x{:.4g} of Lambert's albedo/pi at normal incidence", f.diffuseScale);
  }
  if (!near(f.specularScale, 1.0))
    f.units += fmt::format("; specular x{:.4g} of the ground truth's at normal incidence", f.specularScale);

  if (!near(f.specularReciprocity, 1.0))
    f.notes.push_back(fmt::format(
        "the specular is not reciprocal: f(v,l)/f(l,v) = {:.4g} at n.v = 0.25, n.l = 0.9 (1 for a BRDF){}",
        f.specularReciprocity,
        key ? fmt::format("; its denominator (denom={}) does not divide by 4 n.v n.l / n.l", (*key)[Axis::denom].value)
            : ""));
  if (key && key->is(Axis::denom, "max-ndotv-ndotl"))
    f.notes.push_back(
        "denominator 4 max(n.v, n.l): the radiometric D F G / (4 n.v) where n.l <= n.v, but n.v/n.l times too "
        "dark where n.l > n.v, and 0/0 (NaN) where both dots are 0 or below");
  if (!near(f.diffuseReciprocity, 1.0))
    f.notes.push_back(fmt::format("the diffuse lobe is not reciprocal: f(v,l)/f(l,v) = {:.4g}", f.diffuseReciprocity));
  return f;
}

// ---- Directional albedo ------------------------------------------------------------------

const std::vector<double>& AlbedoTable::roughnessGrid() {
  static const std::vector<double> grid = {0.1, 0.25, 0.5, 0.75, 1.0};
  return grid;
}

const std::vector<double>& AlbedoTable::cosThetaGrid() {
  static const std::vector<double> grid = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  return grid;
}

namespace {

// Nodes per dimension. With 64 x 64 the ground truth's furnace E agrees with a 256 x 256
// grid to 1.3e-6 over the grid (and gives 1 - ln 2 at alpha = 1, n.v = 1; test_compare).
constexpr int kNodes = 64;

// Gauss-Legendre nodes and weights on [0, 1] (Newton on the Legendre recurrence).
void gaussLegendre(int n, std::vector<gt::Real>& x, std::vector<gt::Real>& w) {
  x.resize(static_cast<size_t>(n));
  w.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    gt::Real z = std::cos(gt::kPi * (i + 0.75L) / (n + 0.5L)), dp = 1;
    for (int it = 0; it < 100; ++it) {
      gt::Real p1 = 1, p0 = 0;
      for (int j = 0; j < n; ++j) {
        const gt::Real pm = p0;
        p0 = p1;
        p1 = ((2 * j + 1) * z * p0 - j * pm) / (j + 1);
      }
      dp = n * (z * p1 - p0) / (z * z - 1);
      const gt::Real step = p1 / dp;
      z -= step;
      if (std::fabs(step) < 1e-19L) break;
    }
    x[static_cast<size_t>(i)] = (1 - z) / 2;
    w[static_cast<size_t>(i)] = 1 / ((1 - z * z) * dp * dp);
  }
}

// The half vector at parameter t in [0, 1) of the ground truth's lobe: tan(theta_h) =
// alpha tan(pi t / 2) (GGX's own CDF shape, but smooth in t up to the horizon), and the
// mirror direction l of v about it.
struct HalfVector {
  gt::RGB h, l;
  gt::Real thetaH, vh;
};
HalfVector halfVector(gt::Real t, gt::Real phi, gt::Real alpha, const gt::RGB& v) {
  HalfVector g;
  g.thetaH = std::atan(alpha * std::tan(gt::kPi / 2 * t));
  g.h = {std::sin(g.thetaH) * std::cos(phi), std::sin(g.thetaH) * std::sin(phi), std::cos(g.thetaH)};
  g.vh = v[0] * g.h[0] + v[1] * g.h[1] + v[2] * g.h[2];
  for (int c = 0; c < 3; ++c) g.l[c] = 2 * g.vh * g.h[c] - v[c];
  return g;
}

}  // namespace

AlbedoTable::AlbedoTable() {
  struct SetupInputs {
    const char* name;
    float f0, metalness, albedo;
  };
  std::vector<gt::Real> x, w;
  gaussLegendre(kNodes, x, w);
  for (const SetupInputs& s :
       {SetupInputs{"furnace", 1.0f, 1.0f, 0.0f}, SetupInputs{"dielectric", 0.04f, 0.0f, 1.0f}}) {
    Setup setup{s.name, {}, {}, s.albedo > 0};
    for (double r : roughnessGrid())
      for (double mu : cosThetaGrid()) {
        Point p{r, mu, {}, {}};
        const gt::RGB n{0, 0, 1}, v{std::sqrt(1 - mu * mu), 0, mu};
        const gt::Real alpha = gt::Real(r) * gt::Real(r), dphi = 2 * gt::kPi / kNodes;
        for (int j = 0; j < kNodes; ++j) {
          const gt::Real phi = (j + 0.5L) * dphi;  // midpoint rule: the integrands are periodic in phi
          // Specular, over h: d(omega_l) = 4 (v.h) d(omega_h), d(omega_h) = sin(theta_h) d(theta_h) d(phi),
          // for t up to where l reaches the horizon (found by bisection), Gauss-Legendre in t.
          gt::Real lo = 0, hi = 1;
          for (int it = 0; it < 64; ++it) {
            const gt::Real mid = (lo + hi) / 2;
            (halfVector(mid, phi, alpha, v).l[2] > 0 ? lo : hi) = mid;
          }
          const gt::Real tMax = lo;
          for (int i = 0; i < kNodes; ++i) {
            const gt::Real t = tMax * x[static_cast<size_t>(i)];
            const HalfVector g = halfVector(t, phi, alpha, v);
            if (!(g.vh > 0 && g.l[2] > 0)) continue;
            const gt::Real c = std::cos(gt::kPi / 2 * t), cosH = std::cos(g.thetaH);
            const gt::Real dTheta = alpha * (gt::kPi / 2) / (c * c) * cosH * cosH;  // d(theta_h)/dt
            const gt::Real weight = 4 * g.vh * std::sin(g.thetaH) * dTheta * dphi * tMax * w[static_cast<size_t>(i)];
            p.specular.push_back(
                {record(n, v, g.l, s.albedo, static_cast<float>(r), s.metalness, s.f0), static_cast<double>(weight)});
          }
          // Diffuse, over l: cos(theta_l) d(omega_l) = d(sin^2 theta_l) d(phi) / 2, Gauss-Legendre in sin^2.
          for (int i = 0; setup.diffuse && i < kNodes; ++i) {
            const gt::Real u = x[static_cast<size_t>(i)], sl = std::sqrt(u), cl = std::sqrt(1 - u);
            const gt::RGB l{sl * std::cos(phi), sl * std::sin(phi), cl};
            p.diffuse.push_back({record(n, v, l, s.albedo, static_cast<float>(r), s.metalness, s.f0),
                                 static_cast<double>(w[static_cast<size_t>(i)] * dphi / (2 * cl))});
          }
        }
        setup.points.push_back(std::move(p));
      }
    setup.truth.resize(setup.points.size());
    parallelFor(setup.points.size(), [&](size_t k) {
      gt::Real e = 0;
      for (const Node& node : setup.points[k].specular) e += gt::evaluate(node.record).specular[1] * node.weight;
      for (const Node& node : setup.points[k].diffuse) e += gt::evaluate(node.record).diffuse[1] * node.weight;
      setup.truth[k] = static_cast<double>(e);
    });
    setups_.push_back(std::move(setup));
  }
}

std::vector<AlbedoError> measureAlbedo(const Model& model, const AlbedoTable& table) {
  std::vector<AlbedoError> out;
  for (const auto& setup : table.setups_) {
    AlbedoError err;
    err.setup = setup.name;
    err.points.resize(setup.points.size());
    parallelFor(setup.points.size(), [&](size_t k) {
      const auto& p = setup.points[k];
      double e = 0;
      // The specular lobe alone is the model with albedo 0; the diffuse lobe is what albedo adds.
      for (const auto& node : p.specular) e += model(withAlbedo(node.record, 0.0f))[1] * node.weight;
      for (const auto& node : p.diffuse)
        e += (model(node.record)[1] - model(withAlbedo(node.record, 0.0f))[1]) * node.weight;
      err.points[k] = {p.roughness, p.cosTheta_v, e, setup.truth[k]};
    });
    double sum = 0;
    uint64_t counted = 0;
    for (const auto& p : err.points) {
      if (!std::isfinite(p.variant)) {
        ++err.nonFinite;
        continue;
      }
      const double d = std::fabs(p.variant - p.truth);
      err.maxAbs = std::max(err.maxAbs, d);
      err.maxRel = std::max(err.maxRel, d / p.truth);
      sum += d;
      ++counted;
    }
    err.meanAbs = counted ? sum / static_cast<double>(counted) : 0;
    out.push_back(std::move(err));
  }
  return out;
}

}  // namespace brdfgen::compare
