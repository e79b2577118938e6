#include "model/equivalence.h"

#include <algorithm>

namespace brdfgen {

const std::vector<Equivalence>& equivalences() {
  using K = Equivalence::Kind;
  using H = Equivalence::Holds;
  static const std::vector<Equivalence> list = {
      {K::axisSwap, "ndf=ggx-lagrange",
       "k^2/pi with k = alpha / (|n x h|^2 + (n.h alpha)^2) is a2 / (pi ((n.h)^2 (a2 - 1) + 1)^2): |n x h|^2 = "
       "1 - (n.h)^2 for unit n, h (Lagrange's identity); not where clamp=lecture clamps a2 and not alpha; only where "
       "n.h >= 0: both read NdotH = saturate(n.h), and where n.h < 0 (a backfacing view) the textbook form's "
       "1 - NdotH^2 is 1 while |n x h|^2 is 1 - (n.h)^2",
       Axis::ndf, "ggx", "ggx-lagrange", std::nullopt, Axis::clamp, "lecture", H::nDotHNonNegative},
      {K::axisSwap, "ndf=ggx", "the textbook GGX form of the Lagrange one (see above)", Axis::ndf, "ggx-lagrange",
       "ggx", std::nullopt, Axis::clamp, "lecture", H::nDotHNonNegative},
      {K::axisSwap, "denom=clamped:0 (G form)",
       "D V F n.l with V = G / (4 n.v n.l) is D F G / (4 n.v n.l) n.l wherever n.v n.l > 0 (where it is 0 the G form "
       "is 0/0: the judge then ignores it)",
       Axis::denom, "visibility", "clamped", 0.0, std::nullopt, ""},
      {K::halfAngle, "l.h for v.h",
       "h = (v + l) / |v + l| bisects unit v and l, so v.h = l.h (Filament evaluates F and Burley at l.h)",
       std::nullopt, "", "", std::nullopt, std::nullopt, ""},
      {K::hammonMix, "Hammon's sum as mix()",
       "n.l (n.v (1 - a) + a) + n.v (n.l (1 - a) + a) = mix(2 n.v n.l, n.v + n.l, a): Filament writes "
       "0.5 / mix(2 NoL NoV, NoL + NoV, a)",
       Axis::g, "smith-correlated-fast", "", std::nullopt, std::nullopt, ""},
      {K::cosineMaxZero, "max(n.h, 0) for saturate(n.h)",
       "n.h <= 1 for unit n and h, so saturate(n.h) = max(n.h, 0): LearnOpenGL clamps n.h from below only, and where "
       "the rounded dot exceeds 1 GGX's peak moves (at r = 0.01 by 50 %)",
       std::nullopt, "", "", std::nullopt, std::nullopt, ""},
  };
  return list;
}

bool holdsAt(Equivalence::Holds condition, const double n[3], const double v[3], const double l[3]) {
  switch (condition) {
    case Equivalence::Holds::everywhere: return true;
    // n.h has the sign of n.(v + l), here in double: a sign it gets wrong belongs to an n.h
    // within some 2^-50 of 0, where the two spellings agree far inside any interval
    // (1 - (n.h)^2 against 1)
    case Equivalence::Holds::nDotHNonNegative: {
      double s = 0;
      for (int c = 0; c < 3; ++c) s += n[c] * (v[c] + l[c]);
      return s >= 0;
    }
  }
  return true;
}

std::string_view describe(Equivalence::Holds condition) {
  switch (condition) {
    case Equivalence::Holds::everywhere: return "everywhere on the domain";
    case Equivalence::Holds::nDotHNonNegative: return "n.h >= 0";
  }
  return "";
}

std::vector<Spelled> equivalentSpellings(const VariantKey& key) {
  std::vector<const Equivalence*> apply;
  const Equivalence* folded = nullptr;  // cosineMaxZero: a spelling of its own, not combined
  for (const auto& e : equivalences()) {
    if (e.unlessAxis && key.is(*e.unlessAxis, e.unlessValue)) continue;
    if (e.axis && !key.is(*e.axis, e.from)) continue;
    if (e.kind == Equivalence::Kind::cosineMaxZero) {
      folded = &e;
      continue;
    }
    apply.push_back(&e);
  }
  std::vector<Spelled> out;
  for (size_t mask = 1; mask < (size_t{1} << apply.size()); ++mask) {
    Spelled s{"", key, false, false, false, {}};
    for (size_t i = 0; i < apply.size(); ++i) {
      if (!(mask >> i & 1)) continue;
      const Equivalence& e = *apply[i];
      s.label += (s.label.empty() ? "" : " + ") + std::string(e.name);
      if (e.holds != Equivalence::Holds::everywhere &&
          std::find(s.holds.begin(), s.holds.end(), e.holds) == s.holds.end())
        s.holds.push_back(e.holds);
      switch (e.kind) {
        case Equivalence::Kind::halfAngle: s.halfAngleFromL = true; break;
        case Equivalence::Kind::hammonMix: s.hammonMix = true; break;
        case Equivalence::Kind::axisSwap: s.key[*e.axis] = AxisValue{std::string(e.to), e.toParam}; break;
        case Equivalence::Kind::cosineMaxZero: break;
      }
    }
    if (invalidReason(s.key)) continue;
    out.push_back(std::move(s));
  }
  // Alone, first (the narrowest claim a vector can be credited to), and not combined: folded
  // into the other spellings it would make their intervals unbounded where the rounded n.h
  // exceeds 1 in fp16 (the judge then refuses them there), and combined it would double them.
  if (folded) out.insert(out.begin(), Spelled{std::string(folded->name), key, false, false, true, {}});
  return out;
}

}  // namespace brdfgen
