#include "model/variant_key.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include "model/error.h"
#include "model/terms.h"

namespace brdfgen {

const std::array<AxisInfo, kAxisCount>& axes() {
  static const std::array<AxisInfo, kAxisCount> table = {{
      {Axis::ndf, "ndf", "ndf", "normal distribution D"},
      {Axis::remap, "remap", "remap", "roughness remap r -> alpha"},
      {Axis::clamp, "clamp", "remap", "minimum roughness clamp"},
      {Axis::g, "g", "geometry", "geometry / visibility G, V"},
      {Axis::denom, "denom", "denom", "specular denominator"},
      {Axis::ndotv, "ndotv", "remap", "n.v policy"},
      {Axis::fresnel, "fresnel", "fresnel", "Fresnel F"},
      {Axis::f90, "f90", "fresnel", "Fresnel reflectance at grazing"},
      {Axis::diffuse, "diffuse", "diffuse", "diffuse lobe Fd"},
      {Axis::split, "split", "split", "diffuse/specular energy split"},
      {Axis::dclamp, "dclamp", "ndf", "clamp on D (absent: none)", "none"},
      {Axis::vclamp, "vclamp", "geometry", "clamp on V (absent: none)", "none"},
      {Axis::multiscatter, "multiscatter", "denom", "specular multiple-scattering compensation (absent: none)", "none"},
      {Axis::ndotl, "ndotl", "remap", "n.l policy (absent: saturate)", "saturate"},
  }};
  return table;
}

const AxisInfo& info(Axis a) { return axes()[static_cast<size_t>(a)]; }

std::optional<Axis> parseAxis(std::string_view name) {
  for (const auto& a : axes())
    if (a.name == name) return a.axis;
  return std::nullopt;
}

const std::vector<std::string>& axisValues(Axis axis) {
  static const auto table = [] {
    std::array<std::vector<std::string>, kAxisCount> values;
    for (const TermRow& row : termRows()) {
      auto& list = values[static_cast<size_t>(row.axis)];
      if (std::find(list.begin(), list.end(), row.value) == list.end()) list.emplace_back(row.value);
    }
    return values;
  }();
  return table[static_cast<size_t>(axis)];
}

namespace {

// Values that carry a number. A value listed here without a default needs its number,
// unless the number is derived (resolvedFor): then the user gives none.
struct ParamSpec {
  Axis axis;
  std::string_view value;
  std::optional<double> defaultParam;
  std::string_view meaning;
  bool derived = false;
};
constexpr ParamSpec kParams[] = {
    {Axis::clamp, "perceptual", 0.045, "minimum perceptual roughness"},
    {Axis::clamp, "auto", std::nullopt, "minimum perceptual roughness, derived per NDF, remap and precision", true},
    {Axis::remap, "squared-eps", 0.0005, "variance added to alpha = r^2 + eps (Babylon.js kMinimumVariance)"},
    {Axis::denom, "clamped", 1e-4, "epsilon of max(4 NdotV NdotL, eps)"},
    {Axis::denom, "add-eps", 1e-4, "epsilon of 4 NdotV NdotL + eps (LearnOpenGL's 0.0001)"},
    {Axis::denom, "urp-mobile", 1000.0, "largest specular term D V (URP's fp16 clamp: 1000 now, 100 before)"},
    {Axis::ndotv, "abs-eps", 1e-5, "epsilon of |n.v| + eps"},
    {Axis::ndotv, "saturate-eps", 1e-5, "epsilon of saturate(n.v + eps)"},
    {Axis::ndotl, "saturate-eps", 1e-7, "floor of clamp(n.l, eps, 1) (Babylon.js saturateEps)"},
    {Axis::dclamp, "eps", 1e-6, "epsilon of max(denominator of D, eps)"},
    {Axis::dclamp, "max", 65504.0, "largest D: min(D, max); 65504 is the fp16 maximum"},
    {Axis::vclamp, "eps", 1e-6, "epsilon of max(denominator of V, eps)"},
    {Axis::vclamp, "max", 65504.0, "largest V: min(V, max); 65504 is the fp16 maximum"},
};

const ParamSpec* paramSpec(Axis axis, std::string_view value) {
  for (const auto& p : kParams)
    if (p.axis == axis && p.value == value) return &p;
  return nullptr;
}

std::string joined(const std::vector<std::string>& list) {
  std::string out;
  for (const auto& v : list) out += (out.empty() ? "" : ", ") + v;
  return out;
}

std::string axisNames() {
  std::string out;
  for (const auto& a : axes()) out += (out.empty() ? "" : ", ") + std::string(a.name);
  return out;
}

}  // namespace

std::string formatNumber(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

VariantKey VariantKey::parse(std::string_view text) {
  VariantKey key;
  std::array<bool, kAxisCount> seen{};
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t comma = text.find(',', pos);
    std::string_view item = text.substr(pos, comma == std::string_view::npos ? text.npos : comma - pos);
    pos = comma == std::string_view::npos ? text.size() + 1 : comma + 1;
    size_t eq = item.find('=');
    if (eq == std::string_view::npos)
      throw UserError("variant key item '" + std::string(item) + "' is not axis=value; axes are: " + axisNames());
    std::string_view axisName = item.substr(0, eq), valueText = item.substr(eq + 1);
    auto axis = parseAxis(axisName);
    if (!axis) throw UserError("unknown axis '" + std::string(axisName) + "' in variant key; axes are: " + axisNames());
    const size_t i = static_cast<size_t>(*axis);
    if (seen[i]) throw UserError("axis '" + std::string(axisName) + "' appears twice in the variant key");
    seen[i] = true;
    size_t colon = valueText.find(':');
    std::string_view value = valueText.substr(0, colon);
    const auto& accepted = axisValues(*axis);
    if (std::find(accepted.begin(), accepted.end(), value) == accepted.end())
      throw UserError("unknown value '" + std::string(value) + "' for axis " + std::string(axisName) +
                      "; accepted: " + joined(accepted));
    AxisValue& av = key.values_[i];
    av.value = std::string(value);
    const ParamSpec* spec = paramSpec(*axis, value);
    if (spec && spec->derived) {
      if (colon != std::string_view::npos)
        throw UserError(std::string(axisName) + "=" + std::string(value) + " takes no parameter: brdfgen derives it (" +
                        std::string(spec->meaning) + "); to fix the number yourself use clamp=perceptual:<value>");
    } else if (colon != std::string_view::npos) {
      if (!spec) throw UserError(std::string(axisName) + "=" + std::string(value) + " takes no parameter");
      std::string_view num = valueText.substr(colon + 1);
      double d = 0;
      auto r = std::from_chars(num.data(), num.data() + num.size(), d);
      if (r.ec != std::errc() || r.ptr != num.data() + num.size() || !std::isfinite(d) || d < 0)
        throw UserError("bad parameter '" + std::string(num) + "' for " + std::string(axisName) + "=" +
                        std::string(value) + "; expected a non-negative number (" + std::string(spec->meaning) + ")");
      av.param = d;
    } else if (spec) {
      if (!spec->defaultParam)
        throw UserError(std::string(axisName) + "=" + std::string(value) + " needs a parameter: " +
                        std::string(axisName) + "=" + std::string(value) + ":<" + std::string(spec->meaning) + ">");
      av.param = spec->defaultParam;
    }
  }
  for (const auto& a : axes()) {
    if (seen[static_cast<size_t>(a.axis)]) continue;
    if (a.omittedValue.empty())
      throw UserError("variant key lacks axis '" + std::string(a.name) + "'; accepted: " + joined(axisValues(a.axis)));
    key.values_[static_cast<size_t>(a.axis)].value = std::string(a.omittedValue);
  }
  return key;
}

std::string VariantKey::str() const {
  std::string out;
  for (const auto& a : axes()) {
    const AxisValue& v = (*this)[a.axis];
    if (!a.omittedValue.empty() && v.value == a.omittedValue && !v.param) continue;
    if (!out.empty()) out += ',';
    out += std::string(a.name) + "=" + v.value;
    if (v.param && !hasDerivedParam(a.axis, v.value)) out += ":" + formatNumber(*v.param);
  }
  return out;
}

bool hasDerivedParam(Axis axis, std::string_view value) {
  const ParamSpec* spec = paramSpec(axis, value);
  return spec && spec->derived;
}

bool isResolved(const VariantKey& key) {
  for (const auto& a : axes())
    if (hasDerivedParam(a.axis, key[a.axis].value) && !key[a.axis].param) return false;
  return true;
}

std::optional<std::string> invalidReason(const VariantKey& k) {
  // Validity predicates: each names a combination that is not a meaningful BRDF.
  //
  // Combinations considered and kept valid (each is a BRDF some code base could ship):
  // - denom=visibility with any g: every g value has a V row (G / (4 n.v n.l) folded).
  // - g=kelemen with a G-form denominator: Kelemen's G = n.v n.l / (v.h)^2 never exceeds 1
  //   for v, l above the surface ((v.h)^2 = (1 + v.l) / 2 >= n.v n.l), so it is a
  //   shadowing-masking term like the others (roughness-free in both forms).
  // - g=implicit (no roughness at all) with any NDF: the "implicit" Cook-Torrance of older
  //   engines, crude but a BRDF.
  // - Smith-GGX G with ndf=beckmann or blinn-phong: mismatched, but the mismatch is what
  //   many engines shipped (Blinn-Phong D with Schlick G); flagging it would hide variants.
  // - ndf=ggx-lagrange with clamp=lecture: the lecture clamp guards a2, which D_GGXLagrange
  //   does not read (it reads alpha, as Filament does), but the G terms that read a2 still
  //   see it: not a duplicate of clamp=none, so not invalid (docs/variants.md says so).
  // - diffuse=lambert-lecture (no 1/pi) with split=gltf: mixes conventions, still a BRDF.
  // - fresnel=dielectric-exact with metals' f0: the model treats every f0 as a dielectric
  //   IOR (finite up to f0 = 1); a choice, documented, not a meaningless key.
  const bool noDiffuse = k.is(Axis::diffuse, "none");
  if (noDiffuse != k.is(Axis::split, "none"))
    return std::string(noDiffuse ? "diffuse=none has no diffuse lobe to balance; use split=none"
                                 : "split=none leaves the diffuse lobe unbalanced only when diffuse=none; "
                                   "use split=lecture, split=gltf or split=metalness");
  if (k.is(Axis::fresnel, "dielectric-exact") && !k.is(Axis::f90, "one"))
    return std::string("fresnel=dielectric-exact derives grazing reflectance from the IOR; use f90=one");
  // The clamps on D and V. A clamp that has nothing to act on would be a second
  // spelling of vclamp=none / dclamp=none, so it is not a key of its own:
  // - vclamp acts on the visibility V, which only denom=visibility computes (the G-form
  //   denominators have no V: their own guard is denom=clamped).
  // - g=implicit's V is the constant 1/4: it has no denominator to floor, and min(1/4, max)
  //   is 1/4 for every max a V clamp is meant for.
  // - ndf=blinn-phong's D = (p + 2) / (2 pi) (n.h)^p has no roughness in a denominator
  //   (its a2 enters the exponent p = 2 / a2 - 2, which the roughness clamp guards).
  // Kept valid: dclamp=max with every ndf, vclamp with every other g; a cap or eps that no
  // vector of the domain reaches is still the code an engine writes (docs/identify.md).
  if (!k.is(Axis::vclamp, "none") && !k.is(Axis::denom, "visibility"))
    return std::string("vclamp clamps the visibility term V, which only denom=visibility computes; use vclamp=none");
  if (!k.is(Axis::vclamp, "none") && k.is(Axis::g, "implicit"))
    return std::string("g=implicit's V is the constant 1/4, which vclamp=" + k[Axis::vclamp].value +
                       " cannot change; use vclamp=none");
  if (k.is(Axis::dclamp, "eps") && k.is(Axis::ndf, "blinn-phong"))
    return std::string("ndf=blinn-phong has no denominator for dclamp=eps to floor; use dclamp=none or dclamp=max");
  // The engines' values (docs/variants.md, "Presets"):
  // - g=urp is a visibility fit with no G form, so it needs a V-form denominator, and its own
  //   guard is denom=urp-mobile's; denom=urp-mobile guards that fit's product D V and no other
  //   (it is URP's code under REAL_IS_HALF).
  // - ndf=ggx-urp has its own guard (the + 1e-5 in d): dclamp=eps would be a second one. A cap
  //   (dclamp=max) stays valid, as for every ndf.
  // - fresnel=constant reads no f90 (as dielectric-exact).
  // - f90=from-f0-metallic is a lower bound on a Schlick f90: with no Schlick f90 it has nothing
  //   to act on.
  // - diffuse=burley-alpha reads alpha, which is r itself under remap=linear: diffuse=burley.
  // - multiscatter compensates the single-scattering specular D V F, computed by denom=visibility;
  //   the fit is of the GGX-Smith DFG, so it is valid only with the Smith GGX visibilities.
  const bool urpFit = k.is(Axis::g, "urp"), urpGuard = k.is(Axis::denom, "urp-mobile");
  if (urpFit && !k.is(Axis::denom, "visibility") && !urpGuard)
    return std::string("g=urp is a fit of V F with no G form; use denom=visibility or denom=urp-mobile");
  if (urpGuard && !urpFit)
    return std::string("denom=urp-mobile guards URP's fitted term D V of g=urp; use g=urp or denom=visibility");
  if (urpFit && !k.is(Axis::vclamp, "none"))
    return std::string(
        "g=urp's V = 1 / (max(0.1, (l.h)^2) (4 alpha + 2)) is at most 5: vclamp has nothing to act on; "
        "use vclamp=none");
  if (k.is(Axis::ndf, "ggx-urp") && k.is(Axis::dclamp, "eps"))
    return std::string("ndf=ggx-urp keeps its denominator from 0 with its own + 1e-5; use dclamp=none or dclamp=max");
  if (k.is(Axis::fresnel, "constant") && !k.is(Axis::f90, "one"))
    return std::string("fresnel=constant reads no f90; use f90=one");
  if (k.is(Axis::f90, "from-f0-metallic") && !k.is(Axis::fresnel, "schlick") && !k.is(Axis::fresnel, "schlick-sg"))
    return std::string("f90=from-f0-metallic bounds the f90 of a Schlick Fresnel; use fresnel=schlick or schlick-sg");
  if (k.is(Axis::diffuse, "burley-alpha") && k.is(Axis::remap, "linear"))
    return std::string("diffuse=burley-alpha reads alpha, which is r under remap=linear; use diffuse=burley");
  if (k.is(Axis::ndf, "ggx-urp") && !urpFit)
    return std::string("ndf=ggx-urp is pi D in Unity's light units, the D of URP's fit; use g=urp (or ndf=ggx)");
  // Guards that come in pairs in the code that writes them, kept so in the key space (each
  // doubles the space otherwise): Babylon.js's variance floor on alpha is its only roughness
  // floor, and its n.l floor comes with a guarded n.v.
  if (k.is(Axis::remap, "squared-eps") && !k.is(Axis::clamp, "none"))
    return std::string("remap=squared-eps's added variance is the roughness floor itself; use clamp=none");
  if (k.is(Axis::ndotl, "saturate-eps") && !k.is(Axis::ndotv, "abs-eps") && !k.is(Axis::ndotv, "saturate-eps"))
    return std::string("ndotl=saturate-eps floors n.l where n.v is guarded too; use ndotv=abs-eps or saturate-eps");
  if (!k.is(Axis::multiscatter, "none")) {
    if (!k.is(Axis::denom, "visibility"))
      return std::string("multiscatter compensates the specular D V F of denom=visibility; use denom=visibility");
    if (!k.is(Axis::g, "smith-correlated") && !k.is(Axis::g, "smith-separable"))
      return std::string("multiscatter=" + k[Axis::multiscatter].value +
                         " fits the DFG of GGX with Smith's G; use g=smith-correlated or g=smith-separable");
  }
  return std::nullopt;
}

void requireValid(const VariantKey& key) {
  if (auto why = invalidReason(key)) throw UserError("invalid variant " + key.str() + ": " + *why);
}

// ---- the key space, enumerated by groups -------------------------------------------------
// The validity predicates above couple axes only within these groups, so the valid keys are the
// product of each group's valid value tuples: the space is enumerated, counted and indexed from a
// few thousand tuples instead of the full product of every axis (over 10^8 combinations).
// VariantKey.GroupsAreIndependent checks the claim against every combination of the product; a
// predicate that couples two groups fails it, and then the two groups are merged here.
namespace {

constexpr std::array<uint8_t, kAxisCount> kGroupOf = {
    0,  // ndf       (with dclamp, g, denom, vclamp, multiscatter)
    1,  // remap     (with clamp, diffuse, split)
    1,  // clamp
    0,  // g
    0,  // denom
    2,  // ndotv     (with ndotl)
    3,  // fresnel   (with f90)
    3,  // f90
    1,  // diffuse
    1,  // split
    0,  // dclamp
    0,  // vclamp
    0,  // multiscatter
    2,  // ndotl
};
constexpr size_t kGroups = 4;

// Every axis value with its default parameter, as the enumeration gives it.
AxisValue defaultValue(Axis axis, const std::string& value) {
  const ParamSpec* spec = paramSpec(axis, value);
  return {value, spec ? spec->defaultParam : std::nullopt};
}

struct KeySpaceIndex {
  std::array<std::vector<AxisValue>, kAxisCount> values;  // per axis, in table order
  // Per group: its axes (table order) and its valid tuples, sorted as the odometer meets them
  // (each tuple the value indices of the group's axes).
  std::array<std::vector<size_t>, kGroups> axesOf;
  std::array<std::vector<std::vector<uint8_t>>, kGroups> tuples;
};

const KeySpaceIndex& keySpaceIndex() {
  static const KeySpaceIndex index = [] {
    KeySpaceIndex x;
    for (size_t a = 0; a < kAxisCount; ++a) {
      const Axis axis = axes()[a].axis;
      for (const std::string& v : axisValues(axis)) x.values[a].push_back(defaultValue(axis, v));
      x.axesOf[kGroupOf[a]].push_back(a);
    }
    // The other groups' axes at a valid assignment while one group's tuples are tried: the
    // lecture's key (with independent groups any valid key would do).
    VariantKey base = VariantKey::parse(
        "ndf=ggx,remap=squared,clamp=lecture,g=schlick-ggx-direct,denom=max-ndotv-ndotl,ndotv=saturate,"
        "fresnel=schlick,f90=one,diffuse=lambert-lecture,split=lecture");
    for (size_t g = 0; g < kGroups; ++g) {
      const auto& ax = x.axesOf[g];
      std::vector<uint8_t> t(ax.size(), 0);
      VariantKey k = base;
      for (;;) {
        for (size_t i = 0; i < ax.size(); ++i) k[axes()[ax[i]].axis] = x.values[ax[i]][t[i]];
        if (!invalidReason(k)) x.tuples[g].push_back(t);
        size_t i = ax.size();
        while (i > 0 && ++t[i - 1] == x.values[ax[i - 1]].size()) t[--i] = 0;
        if (i == 0) break;
      }
    }
    return x;
  }();
  return index;
}

// A walk over the axes in table order (the odometer's order: last axis fastest), each group
// narrowed to the range of its tuples that agree with the values chosen so far: tuples are
// sorted by the group's axes in table order, so the range stays contiguous, and the number of
// keys below a prefix is the product of the ranges' sizes.
struct Walk {
  const KeySpaceIndex& x = keySpaceIndex();
  std::array<std::pair<size_t, size_t>, kGroups> range{};
  std::array<size_t, kAxisCount> position{};  // the axis's place within its group's tuple
  Walk() {
    for (size_t g = 0; g < kGroups; ++g) {
      range[g] = {0, x.tuples[g].size()};
      for (size_t i = 0; i < x.axesOf[g].size(); ++i) position[x.axesOf[g][i]] = i;
    }
  }
  size_t below() const {
    size_t n = 1;
    for (const auto& [lo, hi] : range) n *= hi - lo;
    return n;
  }
  // The sub-ranges of axis a's group, one per value it takes within the current range.
  std::vector<std::pair<uint8_t, std::pair<size_t, size_t>>> choices(size_t a) const {
    const size_t g = kGroupOf[a], p = position[a];
    std::vector<std::pair<uint8_t, std::pair<size_t, size_t>>> out;
    for (size_t i = range[g].first; i < range[g].second;) {
      const uint8_t v = x.tuples[g][i][p];
      size_t j = i;
      while (j < range[g].second && x.tuples[g][j][p] == v) ++j;
      out.push_back({v, {i, j}});
      i = j;
    }
    return out;
  }
};

// Visits every key below the walk's prefix: `key` and `code` (the value indices) hold the
// prefix; `withKey` false fills in the codes alone.
template <class Visit>
void visitFrom(Walk& w, size_t a, VariantKey& key, ValueIndices& code, bool withKey, const Visit& visit) {
  if (a == kAxisCount) {
    visit(key, code);
    return;
  }
  const size_t g = kGroupOf[a];
  const auto saved = w.range[g];
  for (const auto& [v, sub] : w.choices(a)) {
    w.range[g] = sub;
    code[a] = v;
    if (withKey) key[axes()[a].axis] = w.x.values[a][v];
    visitFrom(w, a + 1, key, code, withKey, visit);
  }
  w.range[g] = saved;
}

}  // namespace

void forEachValidKey(const std::function<void(const VariantKey&)>& visit) {
  Walk w;
  if (w.below() == 0) return;
  VariantKey key;
  ValueIndices code{};
  visitFrom(w, 0, key, code, true, [&](const VariantKey& k, const ValueIndices&) { visit(k); });
}

void forEachValidCode(const std::function<void(const ValueIndices&)>& visit) {
  Walk w;
  if (w.below() == 0) return;
  VariantKey key;
  ValueIndices code{};
  visitFrom(w, 0, key, code, false, [&](const VariantKey&, const ValueIndices& c) { visit(c); });
}

size_t countValidKeys() {
  static const size_t n = Walk{}.below();
  return n;
}

VariantKey validKeyAt(size_t i) {
  Walk w;
  if (i >= w.below()) throw std::out_of_range("validKeyAt: index past the key space");
  VariantKey key;
  for (size_t a = 0; a < kAxisCount; ++a) {
    const size_t g = kGroupOf[a];
    for (const auto& [v, sub] : w.choices(a)) {
      const auto saved = w.range[g];
      w.range[g] = sub;
      const size_t n = w.below();
      if (i < n) {
        key[axes()[a].axis] = w.x.values[a][v];
        break;
      }
      i -= n;
      w.range[g] = saved;
    }
  }
  return key;
}

uint64_t keySpaceDigest() {
  static const uint64_t digest = [] {
    const KeySpaceIndex& x = keySpaceIndex();
    uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a, 64 bits
    auto byte = [&](unsigned char c) { h = (h ^ c) * 0x100000001b3ull; };
    auto text = [&](std::string_view s) {
      for (unsigned char c : s) byte(c);
      byte('\n');
    };
    // The axes, their values and default numbers in table order: what each code means.
    for (size_t a = 0; a < kAxisCount; ++a) {
      text(axes()[a].name);
      for (const AxisValue& v : x.values[a]) text(v.value + (v.param ? ":" + formatNumber(*v.param) : ""));
    }
    // The valid tuples of each group: the key space is their product.
    for (size_t g = 0; g < kGroups; ++g) {
      text("group");
      for (size_t a : x.axesOf[g]) byte(static_cast<unsigned char>(a));
      for (const auto& t : x.tuples[g]) {
        for (uint8_t v : t) byte(v);
        byte(0xff);
      }
    }
    return h;
  }();
  return digest;
}

std::vector<VariantKey> allValidKeys() {
  std::vector<VariantKey> out;
  out.reserve(countValidKeys());
  forEachValidKey([&](const VariantKey& k) { out.push_back(k); });
  return out;
}

std::optional<std::string> groupedEnumerationMismatch() {
  const KeySpaceIndex& x = keySpaceIndex();
  size_t n = 0;
  std::array<uint8_t, kAxisCount> index{};
  VariantKey key;
  for (size_t a = 0; a < kAxisCount; ++a) key[axes()[a].axis] = x.values[a][0];
  for (;;) {
    if (!invalidReason(key)) {
      ++n;
      for (size_t g = 0; g < kGroups; ++g) {
        std::vector<uint8_t> t;
        for (size_t a : x.axesOf[g]) t.push_back(index[a]);
        if (!std::binary_search(x.tuples[g].begin(), x.tuples[g].end(), t))
          return "valid key " + key.str() + " is not in the grouped enumeration (group " + std::to_string(g) +
                 "'s axes depend on another group's)";
      }
    }
    size_t i = kAxisCount;
    for (;;) {
      if (i == 0) {
        if (n != countValidKeys())
          return "the grouped enumeration has " + std::to_string(countValidKeys()) + " keys, the product " +
                 std::to_string(n) + " (a group's tuples are valid only with some other group's values)";
        return std::nullopt;
      }
      --i;
      if (++index[i] < x.values[i].size()) {
        key[axes()[i].axis] = x.values[i][index[i]];
        break;
      }
      index[i] = 0;
      key[axes()[i].axis] = x.values[i][0];
    }
  }
}

std::optional<VariantKey> withAxisValue(const VariantKey& key, Axis axis, const std::string& value) {
  std::string text;
  for (const auto& a : axes()) {
    const std::string v = a.axis == axis ? value : key[a.axis].value;
    std::string item = std::string(a.name) + "=" + v;
    if (a.axis != axis && key[a.axis].param && !hasDerivedParam(a.axis, v))
      item += ":" + formatNumber(*key[a.axis].param);
    text += (text.empty() ? "" : ",") + item;
  }
  try {
    VariantKey k = VariantKey::parse(text);
    if (invalidReason(k)) return std::nullopt;
    return k;
  } catch (const UserError&) {
    return std::nullopt;
  }
}

}  // namespace brdfgen
