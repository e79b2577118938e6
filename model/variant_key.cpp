#include "model/variant_key.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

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
    {Axis::denom, "clamped", 1e-4, "epsilon of max(4 NdotV NdotL, eps)"},
    {Axis::ndotv, "abs-eps", 1e-5, "epsilon of |n.v| + eps"},
    {Axis::ndotv, "saturate-eps", 1e-5, "epsilon of saturate(n.v + eps)"},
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
  // The clamps on D and V (issue 11). A clamp that has nothing to act on would be a second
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
  return std::nullopt;
}

void requireValid(const VariantKey& key) {
  if (auto why = invalidReason(key)) throw UserError("invalid variant " + key.str() + ": " + *why);
}

namespace {
template <class Visit>
void forEachKey(Visit&& visit) {
  std::array<size_t, kAxisCount> index{};
  VariantKey key;
  for (;;) {
    for (const auto& a : axes()) {
      const size_t i = static_cast<size_t>(a.axis);
      key[a.axis].value = axisValues(a.axis)[index[i]];
      const ParamSpec* spec = paramSpec(a.axis, key[a.axis].value);
      key[a.axis].param = spec ? spec->defaultParam : std::nullopt;
    }
    if (!invalidReason(key)) visit(key);
    size_t i = kAxisCount;
    while (i-- > 0) {
      if (++index[i] < axisValues(static_cast<Axis>(i)).size()) break;
      index[i] = 0;
      if (i == 0) return;
    }
  }
}
}  // namespace

std::vector<VariantKey> allValidKeys() {
  std::vector<VariantKey> out;
  forEachKey([&](const VariantKey& k) { out.push_back(k); });
  return out;
}

size_t countValidKeys() {
  size_t n = 0;
  forEachKey([&](const VariantKey&) { ++n; });
  return n;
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
