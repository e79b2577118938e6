#include "conformance/recommend/domain.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "conformance/judge/verdict.h"
#include "conformance/recommend/budget.h"

namespace brdfgen::recommend {
namespace {

using Vec = std::array<double, 3>;

Vec normalized(Vec a) {
  const double len = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return {a[0] / len, a[1] / len, a[2] / len};
}

// The unit vector at cos(theta) = c from `axis`, at azimuth phi about it.
Vec around(Vec axis, double c, double phi) {
  axis = normalized(axis);
  const Vec helper = std::fabs(axis[2]) < 0.9 ? Vec{0, 0, 1} : Vec{1, 0, 0};
  const Vec t = normalized({helper[1] * axis[2] - helper[2] * axis[1], helper[2] * axis[0] - helper[0] * axis[2],
                            helper[0] * axis[1] - helper[1] * axis[0]});
  const Vec b = {axis[1] * t[2] - axis[2] * t[1], axis[2] * t[0] - axis[0] * t[2], axis[0] * t[1] - axis[1] * t[0]};
  const double s = std::sqrt(std::max(0.0, 1 - c * c));
  Vec out;
  for (int i = 0; i < 3; ++i) out[i] = c * axis[i] + s * (std::cos(phi) * t[i] + std::sin(phi) * b[i]);
  return normalized(out);
}

// The stress categories (outside the contract) are no scene's inputs; `random` is replaced by the
// scene's own draws.
bool stress(std::string_view name) { return name == "unnormalized" || name == "huge"; }
// `workflow` is `random` with f0 derived from albedo: a scene's own draws stand for both.
bool drawnByTheScene(std::string_view name) { return name == "workflow"; }

// Moves a record's material inputs into the scene's: roughness clamped into its range, fixed
// metalness and f0 set, black albedo without a diffuse lobe. The geometry stays.
void restrict(vectors::BrdfInput& in, const MaterialFacts& m) {
  in.roughness = static_cast<float>(std::clamp<double>(in.roughness, m.roughness.min, m.roughness.max));
  if (m.metalness) in.metalness = static_cast<float>(*m.metalness);
  if (m.f0)
    for (int c = 0; c < 3; ++c) in.f0[c] = static_cast<float>((*m.f0)[c]);
  if (!m.diffuse) in.albedo[0] = in.albedo[1] = in.albedo[2] = 0.0f;
}

void keep(Domain& d, const vectors::BrdfInput& in, size_t category, ref::Format format) {
  const vectors::BrdfInput r = conformance::roundInput(in, format);
  if (!conformance::inContract(r, format)) return;
  d.records.push_back(r);
  d.category.push_back(static_cast<uint8_t>(category));
}

// The stiff categories, each in full, restricted by `restrictTo` when given.
void addStiff(Domain& d, const MaterialFacts* restrictTo, ref::Format format, uint64_t seed,
              const StiffCategories& only) {
  const auto& cats = vectors::categories();
  for (size_t c = 0; c < cats.size(); ++c) {
    if (cats[c].fixedCount == 0 || stress(cats[c].name) || (restrictTo && drawnByTheScene(cats[c].name))) continue;
    if (only && std::find(only->begin(), only->end(), c) == only->end()) continue;
    d.categories.push_back(c);
    for (uint64_t i = 0; i < cats[c].fixedCount; ++i) {
      vectors::BrdfInput in = cats[c].make(seed, i);
      if (restrictTo) restrict(in, *restrictTo);
      keep(d, in, c, format);
    }
  }
}

}  // namespace

Domain sceneDomain(const Scene& scene, Precision precision, uint64_t randomCount, uint64_t seed,
                   const StiffCategories& stiff) {
  const ref::Format format = ref::formatOf(precision);
  const MaterialFacts& m = scene.material;
  Domain d;
  d.description = describe(scene);
  const size_t random = vectors::categoryIndex("random");
  d.categories.push_back(random);
  for (uint64_t i = 0; i < randomCount; ++i) {
    uint64_t stream = 0;
    auto u = [&] { return vectors::uniform01(seed, i, stream++); };
    auto uniformIn = [&](double lo, double hi) { return lo + (hi - lo) * u(); };
    auto sphere = [&] { return around({0, 0, 1}, uniformIn(-1, 1), uniformIn(0, 2 * std::numbers::pi)); };
    // The scene's lights in turn. A directional light fixes l in world space, a fixed spot keeps
    // -l inside its outer cone; a point light, or any light placed at run time, can come from
    // anywhere. Normals and views are free (any surface, any camera), so l fixes no angle to n.
    const SceneLight& light = scene.lights[i % scene.lights.size()];
    Vec l = sphere();
    if (light.type == LightType::directional && light.fixed) {
      l = {-light.direction[0], -light.direction[1], -light.direction[2]};
    } else if (light.type == LightType::spot && light.fixed) {
      const Vec toSurface = around(light.direction, uniformIn(light.cosOuter, 1.0), uniformIn(0, 2 * std::numbers::pi));
      l = {-toSurface[0], -toSurface[1], -toSurface[2]};
    }
    // A lit, visible surface: n.l and n.v in [0.01, 1]; the grazing category has the edges.
    const Vec n = around(l, uniformIn(0.01, 1.0), uniformIn(0, 2 * std::numbers::pi));
    const Vec v = around(n, uniformIn(0.01, 1.0), uniformIn(0, 2 * std::numbers::pi));
    vectors::BrdfInput in{};
    for (int c = 0; c < 3; ++c) {
      in.n[c] = static_cast<float>(n[c]);
      in.v[c] = static_cast<float>(v[c]);
      in.l[c] = static_cast<float>(l[c]);
      in.albedo[c] = m.diffuse ? static_cast<float>(u()) : 0.0f;
    }
    in.roughness =
        static_cast<float>(m.roughness.constant() ? m.roughness.min : uniformIn(m.roughness.min, m.roughness.max));
    in.metalness = static_cast<float>(m.metalness ? *m.metalness : u());
    for (int c = 0; c < 3; ++c) in.f0[c] = static_cast<float>(m.f0 ? (*m.f0)[c] : u());
    keep(d, in, random, format);
  }
  addStiff(d, &m, format, seed, stiff);
  return d;
}

Domain contractDomain(Precision precision, uint64_t randomCount, uint64_t seed, const StiffCategories& stiff) {
  const ref::Format format = ref::formatOf(precision);
  Domain d;
  d.description = "the contract's domain (unit n, v, l; roughness, metalness, albedo, f0 in [0, 1])";
  const size_t random = vectors::categoryIndex("random");
  d.categories.push_back(random);
  for (uint64_t i = 0; i < randomCount; ++i) keep(d, vectors::categories()[random].make(seed, i), random, format);
  addStiff(d, nullptr, format, seed, stiff);
  return d;
}

Domain draws(const Domain& domain) {
  Domain d;
  d.description = domain.description;
  for (size_t c : domain.categories)
    if (budgeted(vectors::categories()[c].name)) d.categories.push_back(c);
  for (size_t i = 0; i < domain.records.size(); ++i)
    if (budgeted(vectors::categories()[domain.category[i]].name)) {
      d.records.push_back(domain.records[i]);
      d.category.push_back(domain.category[i]);
    }
  return d;
}

Domain subsetOf(const Domain& domain, size_t count) {
  Domain d;
  d.description = domain.description;
  d.categories = domain.categories;
  const size_t step = std::max<size_t>(1, domain.records.size() / std::max<size_t>(1, count));
  for (size_t i = 0; i < domain.records.size(); i += step) {
    d.records.push_back(domain.records[i]);
    d.category.push_back(domain.category[i]);
  }
  return d;
}

}  // namespace brdfgen::recommend
