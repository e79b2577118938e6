#include "conformance/judge/verdict.h"

#include <cmath>

#include "conformance/judge/judge_lanes.h"
#include "conformance/judge/test_hooks.h"
#include "model/blend_spellings.h"
#include "model/brdf_direct.h"
#include "model/equivalence.h"
#include "model/interval.h"

namespace brdfgen::conformance {
namespace {

template <class T>
ref::Inputs<T> toInputs(const vectors::BrdfInput& in, bool workflowF0 = false) {
  auto v3 = [](const float* f) { return ref::Vec3<T>(T(f[0]), T(f[1]), T(f[2])); };
  ref::Inputs<T> r;
  r.n = v3(in.n);
  r.v = v3(in.v);
  r.l = v3(in.l);
  r.albedo = v3(in.albedo);
  r.roughness = T(in.roughness);
  r.metalness = T(in.metalness);
  r.f0 = v3(in.f0);
  // --inputs workflow: the include derives f0 from the base colour itself, in its precision
  if (workflowF0) r.f0 = mix(ref::Vec3<T>(T(0.04), T(0.04), T(0.04)), r.albedo, r.metalness);
  return r;
}

// What is judged: brdf_direct itself, or the term probe's (D, G|V, F.x).
enum class Output { direct, terms };

template <class T>
ref::Vec3<T> evaluate(Output what, const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput& in,
                      ref::Spelling spelling = {}, bool workflowF0 = false) {
  const auto inputs = toInputs<T>(in, workflowF0);
  return what == Output::direct ? ref::brdf_direct(plan, key, inputs, spelling)
                                : ref::brdf_terms(plan, key, inputs, spelling);
}

template <ref::Format F>
using Iv3 = std::array<ref::Interval<F>, 3>;

template <ref::Format F>
Iv3<F> intervalOf(Output what, const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput& in,
                  ref::Spelling spelling = {}, bool workflowF0 = false) {
  const auto out = evaluate<ref::Interval<F>>(what, plan, key, in, spelling, workflowF0);
  return {out.x, out.y, out.z};
}

// The hull of every form of the key's blends (model/blend_spellings.h): brdf_direct only.
template <ref::Format F>
Iv3<F> blendHullOf(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput& in, ref::Spelling spelling,
                   bool workflowF0) {
  const auto forms = ref::blendForms(plan, key, toInputs<ref::Interval<F>>(in, workflowF0), spelling);
  ref::Vec3<ref::Interval<F>> h = forms.front();
  for (size_t k = 1; k < forms.size(); ++k) h = hull(h, forms[k]);
  Iv3<F> r = {h.x, h.y, h.z};
  const Iv3<F> own = {forms.front().x, forms.front().y, forms.front().z};
  // where the key's form already reaches an infinity, the others may make NaN of it (inf - inf):
  // they add that NaN there and nothing else (not the "anything" of an unbounded sum)
  for (int c = 0; c < 3; ++c)
    if (std::isinf(own[c].lo) || std::isinf(own[c].hi)) {
      r[c] = own[c];
      r[c].nan = true;
    }
  return r;
}

template <ref::Format F>
bool inside(const Iv3<F>& iv, const float d[3]) {
  for (int c = 0; c < 3; ++c)
    if (!iv[c].contains(d[c])) return false;
  return true;
}

// An alternative spelling is admitted on a vector only where it is as defined as the key's
// own: where one spelling has a singularity (0/0) the other has not, the two are not the
// same function there, and "anything" from the singular one must not pass a real error.
// A spelling that may overflow where the key's own may not (the textbook GGX D in fp16) keeps
// its finite lower bound and is admitted; one that may be NaN, or anything, is not.
// A blend's forms (model/blend_spellings.h) are the key's function everywhere, with no
// singularity of their own: they turn an overflow the key's own interval already admits into
// NaN (A + (B - A) m with B = inf is inf - inf). There they are admitted with their NaN, and the
// vector counts as unstable, as the key's own inf would.
template <ref::Format F>
bool admissible(const Iv3<F>& alt, const Iv3<F>& own, bool blends) {
  for (int c = 0; c < 3; ++c) {
    if (blends && (std::isinf(own[c].lo) || std::isinf(own[c].hi))) continue;
    if (alt[c].nan && !own[c].nan) return false;
    if (alt[c].anything() && !own[c].anything()) return false;
  }
  return true;
}

// std::fmax without the library call (GCC calls libm's for its NaN rule: seven calls per
// vector, a few per cent of the lanes judge's time): the larger of a and b, the other where
// one is NaN. The callers' operands are magnitudes, ratios of magnitudes or NaN, never -0, so
// the one case where fmax may return either operand (+0 against -0) does not arise.
inline double fmaxOf(double a, double b) { return a != a ? b : (b > a ? b : a); }

template <ref::Format F>
double marginOf(const Iv3<F>& iv, const float d[3]) {
  double m = std::numeric_limits<double>::quiet_NaN();
  for (int c = 0; c < 3; ++c) {
    if (!iv[c].finite() || !std::isfinite(d[c])) continue;
    const double w = 0.5 * (iv[c].hi - iv[c].lo), centre = 0.5 * (iv[c].hi + iv[c].lo);
    const double x = w > 0 ? std::fabs(d[c] - centre) / w : (d[c] == centre ? 0.0 : ref::kInf);
    m = std::isnan(m) ? x : fmaxOf(m, x);
  }
  return m;
}

template <ref::Format F>
double resolutionOf(const Iv3<F>& iv, const std::array<double, 3>& model) {
  int at = 0;
  for (int c = 1; c < 3; ++c)
    if (std::fabs(model[c]) > std::fabs(model[at])) at = c;
  const auto& x = iv[at];
  if (!x.finite()) return ref::kInf;
  const double w = 0.5 * (x.hi - x.lo), centre = std::fabs(0.5 * (x.hi + x.lo));
  if (centre == 0) return w == 0 ? 0.0 : std::numeric_limits<double>::quiet_NaN();
  return w / centre;
}

bool holdsOn(const Spelling& sp, const vectors::BrdfInput& in) {
  if (sp.holds.empty()) return true;
  const double n[3] = {in.n[0], in.n[1], in.n[2]}, v[3] = {in.v[0], in.v[1], in.v[2]},
               l[3] = {in.l[0], in.l[1], in.l[2]};
  for (Equivalence::Holds h : sp.holds)
    if (!holdsAt(h, n, v, l)) return false;
  return true;
}

struct SetupView {
  Output what;
  const TermPlan& plan;
  const VariantKey& key;
  bool workflowF0;
  const std::vector<Spelling>* alternatives;
};

// judge_lanes.h's Summary of one vector, one vector at a time: the device values d against
// the key's own intervals iv and the double model's value.
template <ref::Format F>
judge_lanes::Summary summaryOf(const Iv3<F>& iv, const std::array<double, 3>& model, const float d[3]) {
  judge_lanes::Summary r{0, 0, 0, 0, false, false, false, false};
  double mag = 0;
  for (int c = 0; c < 3; ++c) {
    if (!std::isfinite(model[c])) r.modelNonFinite = true;
    if (!std::isfinite(d[c])) r.deviceNonFinite = true;
    if (iv[c].anything()) r.unbounded = true;
    mag = fmaxOf(mag, std::fabs(model[c]));
  }
  const double floor = ref::traits(F).minNormal();
  for (int c = 0; c < 3; ++c) {
    r.relError = fmaxOf(r.relError, std::fabs(d[c] - model[c]) / fmaxOf(mag, floor));
    r.ulpError = fmaxOf(r.ulpError, ref::ulpDistance(d[c], model[c], F));
  }
  r.resolution = resolutionOf<F>(iv, model);
  r.margin = marginOf<F>(iv, d);
  r.inside = inside(iv, d);
  return r;
}

// The key's own part of the judgement given its own interval `iv` of this input and the double
// model's value (evaluate<double>, or the lanes'), and where the lanes computed it, their summary
// of the device values against both (the same bits as summaryOf's: judge_lanes.h): every field
// of j, and whether that decides it (the device values inside: a pass). Where it does not, the
// key's other spellings and the warn tier decide (judgeMissInto, or judgeMissesOnLanes for a
// batch of such vectors).
// (Written into j, the caller's: judgeAllIn's output, which a returned Judgement would reach
// through one more copy per vector. Every field of j is assigned below, and none is cleared
// first: value-initializing the whole Judgement compiled to a `rep stos`, whose start-up cost
// was half of this function's time. A field added to Judgement must be assigned here.)
template <ref::Format F>
bool judgeOwnInto(Judgement& j, const float d[3], const Iv3<F>& iv, const std::array<double, 3>& model,
                  const judge_lanes::Summary* lanes = nullptr) {
  const judge_lanes::Summary own = lanes ? *lanes : summaryOf<F>(iv, model, d);
  j.verdict = own.inside ? Verdict::pass : Verdict::fail;  // (a miss's is set by the caller's next step)
  j.spelling = -1;
  j.certified = false;
  j.marginBound = std::numeric_limits<double>::quiet_NaN();
  j.reference = model;
  for (int c = 0; c < 3; ++c) {
    j.device[c] = d[c];
    j.lo[c] = iv[c].lo;
    j.hi[c] = iv[c].hi;
    j.admitsNan[c] = iv[c].nan;
  }
  j.modelNonFinite = own.modelNonFinite;
  j.deviceNonFinite = own.deviceNonFinite;
  j.unbounded = own.unbounded;
  j.relError = own.relError;
  j.ulpError = own.ulpError;
  j.resolution = own.resolution;
  j.margin = own.margin;  // (an other spelling that admits the values has its own)
  return own.inside;
}

// The other spelling a's interval of this input (the hull of its blends' forms where it blends).
template <ref::Format F>
Iv3<F> intervalOfAlternative(const SetupView& s, size_t a, const vectors::BrdfInput& in) {
  const Spelling& sp = (*s.alternatives)[a];
  const ref::Spelling spelling{sp.halfAngleFromL, sp.hammonMix, sp.cosineMaxZero};
  return sp.blends && s.what == Output::direct ? blendHullOf<F>(sp.plan, sp.key, in, spelling, s.workflowF0)
                                               : intervalOf<F>(s.what, sp.plan, sp.key, in, spelling, s.workflowF0);
}

// A vector the key's own interval does not admit, one at a time: the key's other spellings
// (include mode), the hull of their intervals, tried in turn, each only where it is the key's
// function; then the warn tier, the key's own and then each admissible other spelling's.
template <ref::Format F>
void judgeMissInto(Judgement& j, const SetupView& s, const vectors::BrdfInput& in, const float d[3], const Iv3<F>& iv) {
  const size_t alternatives = s.alternatives ? s.alternatives->size() : 0;
  std::vector<bool> ok(alternatives);
  for (size_t a = 0; a < alternatives; ++a) {
    const Spelling& sp = (*s.alternatives)[a];
    if (!holdsOn(sp, in)) continue;
    const Iv3<F> alt = intervalOfAlternative<F>(s, a, in);
    ok[a] = admissible<F>(alt, iv, sp.blends);
    if (ok[a] && inside(alt, d)) {
      j.verdict = Verdict::pass;
      j.spelling = static_cast<int>(a);
      j.margin = marginOf<F>(alt, d);
      return;
    }
  }
  ref::LoosenessScope loose(warnLooseness(F));
  if (inside(intervalOf<F>(s.what, s.plan, s.key, in, {}, s.workflowF0), d)) {
    j.verdict = Verdict::warn;
    return;
  }
  for (size_t a = 0; a < alternatives; ++a) {
    if (!ok[a]) continue;
    if (inside(intervalOfAlternative<F>(s, a, in), d)) {
      j.verdict = Verdict::warn;
      j.spelling = static_cast<int>(a);
      return;
    }
  }
  j.verdict = Verdict::fail;
}

template <ref::Format F>
void judgeGivenInto(Judgement& j, const SetupView& s, const vectors::BrdfInput& in, const float d[3], const Iv3<F>& iv,
                    const std::array<double, 3>& model, const judge_lanes::Summary* lanes = nullptr) {
  if (!judgeOwnInto<F>(j, d, iv, model, lanes)) judgeMissInto<F>(j, s, in, d, iv);
}

// judgeMissInto for judge_lanes::lanes() vectors at once, of which the first `used` count (the
// rest pad the batch: copies, whose results are dropped): in[c], their device values at
// dev[3 c], their own intervals own[c], their judgements *out[c], whose own part judgeOwnInto
// wrote. The same decisions in the same order, lane by lane: each spelling's intervals on the
// lanes (the same bits, in either tier: judge_lanes.h), a blend's hull of its forms too, for
// every lane at once; a lane takes the first spelling that holds on it, is admissible and admits
// its values; then, in the warn tier, the key's own, and then the first admissible other spelling
// that admits them.
template <ref::Format F>
void judgeMissesOnLanes(const SetupView& s, const vectors::BrdfInput* in, const float* dev, const Iv3<F>* own,
                        size_t used, Judgement* const* out) {
  const size_t alternatives = s.alternatives ? s.alternatives->size() : 0;
  bool decided[judge_lanes::kMaxLanes] = {};
  std::vector<std::array<bool, judge_lanes::kMaxLanes>> ok(alternatives);
  Iv3<F> alt[judge_lanes::kMaxLanes];
  // intervalOfAlternative on the lanes, in the current tier, into alt
  auto alternativeOnLanes = [&](size_t a) {
    const Spelling& sp = (*s.alternatives)[a];
    const ref::Spelling spelling{sp.halfAngleFromL, sp.hammonMix, sp.cosineMaxZero};
    if (sp.blends && s.what == Output::direct)
      judge_lanes::blendHull<F>(sp.plan, sp.key, in, spelling, s.workflowF0, alt);
    else
      judge_lanes::intervals<F>(sp.plan, sp.key, in, s.what == Output::terms, spelling, s.workflowF0, alt);
  };
  for (size_t a = 0; a < alternatives; ++a) {
    const Spelling& sp = (*s.alternatives)[a];
    bool holds[judge_lanes::kMaxLanes] = {}, any = false;
    for (size_t c = 0; c < used; ++c) any |= holds[c] = !decided[c] && holdsOn(sp, in[c]);
    ok[a].fill(false);
    if (!any) continue;
    alternativeOnLanes(a);
    for (size_t c = 0; c < used; ++c) {
      if (!holds[c]) continue;
      const float* d = dev + 3 * c;
      ok[a][c] = admissible<F>(alt[c], own[c], sp.blends);
      if (ok[a][c] && inside(alt[c], d)) {
        Judgement& j = *out[c];
        j.verdict = Verdict::pass;
        j.spelling = static_cast<int>(a);
        j.margin = marginOf<F>(alt[c], d);
        decided[c] = true;
      }
    }
  }
  bool any = false;
  for (size_t c = 0; c < used; ++c) {
    if (!decided[c]) out[c]->verdict = Verdict::fail;
    any |= !decided[c];
  }
  if (!any) return;
  ref::LoosenessScope loose(warnLooseness(F));
  judge_lanes::intervals<F>(s.plan, s.key, in, s.what == Output::terms, {}, s.workflowF0, alt);
  for (size_t c = 0; c < used; ++c)
    if (!decided[c] && inside(alt[c], dev + 3 * c)) {
      out[c]->verdict = Verdict::warn;
      decided[c] = true;
    }
  for (size_t a = 0; a < alternatives; ++a) {
    bool wanted[judge_lanes::kMaxLanes] = {};
    any = false;
    for (size_t c = 0; c < used; ++c) any |= wanted[c] = !decided[c] && ok[a][c];
    if (!any) continue;
    alternativeOnLanes(a);
    for (size_t c = 0; c < used; ++c) {
      if (!wanted[c]) continue;
      if (inside(alt[c], dev + 3 * c)) {
        out[c]->verdict = Verdict::warn;
        out[c]->spelling = static_cast<int>(a);
        decided[c] = true;
      }
    }
  }
}

template <ref::Format F>
Judgement judgeIn(const SetupView& s, const vectors::BrdfInput& in, const float d[3]) {
  const auto model = evaluate<double>(s.what, s.plan, s.key, in, {}, s.workflowF0);
  Judgement j;
  judgeGivenInto<F>(j, s, in, d, intervalOf<F>(s.what, s.plan, s.key, in, {}, s.workflowF0),
                    {model.x, model.y, model.z});
  return j;
}

// n inputs, judge_lanes::lanes() at a time where the CPU has lanes (the same intervals, bit for
// bit: judge_lanes.h), the rest one at a time. With marginCap, the filter first (judgeBatchFiltered):
// the vectors it cannot decide are gathered, lanes() at a time, for the full judge (a last partial
// batch padded with copies of its last vector, whose results are dropped).
template <ref::Format F>
void judgeAllIn(const SetupView& s, const vectors::BrdfInput* in, const float* device, size_t stride, size_t n,
                Judgement* out, const double* marginCap = nullptr, uint64_t* certified = nullptr) {
  size_t i = 0;
  const size_t k = static_cast<size_t>(judge_lanes::lanes());
  if (k > 0 && ref::tLooseness == 0) {
    Iv3<F> iv[judge_lanes::kMaxLanes];
    std::array<double, 3> model[judge_lanes::kMaxLanes];
    judge_lanes::Summary summary[judge_lanes::kMaxLanes];
    // The vectors the key's own interval does not admit, gathered lanes() at a time for the
    // other spellings and the warn tier (judgeMissesOnLanes; a last partial batch padded with
    // copies of its last vector, whose results are dropped).
    vectors::BrdfInput missIn[judge_lanes::kMaxLanes];
    float missDev[judge_lanes::kMaxLanes * 3];
    Iv3<F> missOwn[judge_lanes::kMaxLanes];
    Judgement* missOut[judge_lanes::kMaxLanes];
    size_t misses = 0;
    auto judgeMisses = [&] {
      for (size_t c = misses; c < k; ++c) {
        missIn[c] = missIn[misses - 1];
        missOwn[c] = missOwn[misses - 1];
        for (int ch = 0; ch < 3; ++ch) missDev[3 * c + ch] = missDev[3 * (misses - 1) + ch];
      }
      judgeMissesOnLanes<F>(s, missIn, missDev, missOwn, misses, missOut);
      misses = 0;
    };
    // the full judge of lanes() vectors at in[0..k), device values at dev[c * dstride]
    auto full = [&](const vectors::BrdfInput* at, const float* dev, size_t dstride, const size_t* index, size_t used) {
      judge_lanes::intervals<F>(s.plan, s.key, at, s.what == Output::terms, {}, s.workflowF0, iv, model, dev, dstride,
                                summary);
      for (size_t c = 0; c < used; ++c) {
        const float* d = dev + c * dstride;
        if (judgeOwnInto<F>(out[index[c]], d, iv[c], model[c], &summary[c])) continue;
        missIn[misses] = at[c];
        for (int ch = 0; ch < 3; ++ch) missDev[3 * misses + ch] = d[ch];
        missOwn[misses] = iv[c];
        missOut[misses++] = &out[index[c]];
        if (misses == k) judgeMisses();
      }
    };
    // the full judge of the k vectors from in[i], in place
    auto fullAt = [&](size_t i) {
      size_t index[judge_lanes::kMaxLanes];
      for (size_t c = 0; c < k; ++c) index[c] = i + c;
      full(in + i, device + i * stride, stride, index, k);
    };
    if (marginCap && s.what == Output::direct) {
      judge_lanes::Certificate cert[judge_lanes::kMaxLanes];
      vectors::BrdfInput pendingIn[judge_lanes::kMaxLanes];
      float pendingDev[judge_lanes::kMaxLanes * 3];
      size_t pendingIndex[judge_lanes::kMaxLanes], pending = 0;
      uint64_t decided = 0;
      auto flush = [&](size_t used) {
        for (size_t c = used; c < k; ++c) {  // padding
          pendingIn[c] = pendingIn[used - 1];
          for (int ch = 0; ch < 3; ++ch) pendingDev[3 * c + ch] = pendingDev[3 * (used - 1) + ch];
        }
        full(pendingIn, pendingDev, 3, pendingIndex, used);
        pending = 0;
      };
      for (; i + k <= n; i += k) {
        bool any = false;  // a batch none of whose vectors may be filtered goes to the full judge
        for (size_t c = 0; c < k; ++c) any = any || marginCap[i + c] >= 0;
        if (!any) {
          fullAt(i);
          continue;
        }
        judge_lanes::certify<F>(s.plan, s.key, in + i, s.workflowF0, device + i * stride, stride, cert);
        for (size_t c = 0; c < k; ++c) {
          const size_t at = i + c;
          const float* d = device + at * stride;
          if (marginCap[at] >= 0 && cert[c].inside && cert[c].marginBound <= marginCap[at]) {
            Judgement& j = out[at];
            j.verdict = Verdict::pass;
            j.spelling = -1;
            j.deviceNonFinite = j.modelNonFinite = j.unbounded = false;
            j.relError = cert[c].relError;
            j.ulpError = cert[c].ulpError;
            j.reference = cert[c].model;
            for (int ch = 0; ch < 3; ++ch) {
              j.device[ch] = d[ch];
              j.lo[ch] = j.hi[ch] = std::numeric_limits<double>::quiet_NaN();
              j.admitsNan[ch] = false;
            }
            j.margin = j.resolution = std::numeric_limits<double>::quiet_NaN();
            j.certified = true;
            j.marginBound = cert[c].marginBound;
            ++decided;
            continue;
          }
          pendingIn[pending] = in[at];
          for (int ch = 0; ch < 3; ++ch) pendingDev[3 * pending + ch] = d[ch];
          pendingIndex[pending++] = at;
          if (pending == k) flush(k);
        }
      }
      if (pending > 0) flush(pending);
      if (certified) *certified += decided;
    } else {
      for (; i + k <= n; i += k) fullAt(i);
    }
    if (misses > 0) judgeMisses();
  }
  for (; i < n; ++i) out[i] = judgeIn<F>(s, in[i], device + i * stride);
}

template <ref::Format F>
Judgement judgeFormat(Output what, const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput& in,
                      const float d[3]) {
  return judgeIn<F>(SetupView{what, plan, key, false, nullptr}, in, d);
}

// The locals in evaluation order, with their names, for unstableTerm.
template <class T>
std::vector<std::pair<const char*, std::array<T, 3>>> localsOf(const ref::Locals<T>& L, const TermPlan& plan) {
  std::vector<std::pair<const char*, std::array<T, 3>>> out;
  auto s = [](const T& x) { return std::array<T, 3>{x, x, x}; };
  auto v = [](const ref::Vec3<T>& x) { return std::array<T, 3>{x.x, x.y, x.z}; };
  out.push_back({"h", v(L.h)});
  out.push_back({"NdotH", s(L.NdotH)});
  out.push_back({"VdotH", s(L.VdotH)});
  const std::pair<Slot, std::array<T, 3>> slots[] = {{Slot::NdotL, s(L.NdotL)},
                                                     {Slot::NdotV, s(L.NdotV)},
                                                     {Slot::r, s(L.r)},
                                                     {Slot::alpha, s(L.alpha)},
                                                     {Slot::a2, s(L.a2)},
                                                     {Slot::D, s(L.D)},
                                                     {Slot::f90, s(L.f90)},
                                                     {Slot::F, v(L.F)},
                                                     {Slot::G, s(L.G)},
                                                     {Slot::V, s(L.V)},
                                                     {Slot::spec, v(L.spec)},
                                                     {Slot::Fd, s(L.Fd)},
                                                     {Slot::diffuse, v(L.diffuse)}};
  for (const auto& [slot, value] : slots)
    if (plan.has(slot)) out.push_back({name(slot).data(), value});
  return out;
}

template <ref::Format F>
std::string unstableTermIn(const JudgeSetup& s, const vectors::BrdfInput& in, int spelling) {
  const bool own = spelling < 0 || static_cast<size_t>(spelling) >= s.alternatives.size();
  const TermPlan& plan = own ? s.plan : s.alternatives[spelling].plan;
  const VariantKey& key = own ? s.key : s.alternatives[spelling].key;
  const ref::Spelling sp =
      own ? ref::Spelling{}
          : ref::Spelling{s.alternatives[spelling].halfAngleFromL, s.alternatives[spelling].hammonMix,
                          s.alternatives[spelling].cosineMaxZero};
  const auto exact = localsOf(ref::brdf_locals(plan, key, toInputs<double>(in, s.workflowF0), sp), plan);
  const auto iv = localsOf(ref::brdf_locals(plan, key, toInputs<ref::Interval<F>>(in, s.workflowF0), sp), plan);
  for (size_t k = 0; k < exact.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      const auto& x = iv[k].second[c];
      if (std::isfinite(exact[k].second[c]) && (x.nan || std::isinf(x.lo) || std::isinf(x.hi)))
        return std::string(exact[k].first) + (x.nan ? " (may be NaN)" : " (may overflow)");
    }
  return "";
}

}  // namespace

template <ref::Format F>
judge_lanes::Summary summaryForTest(const std::array<ref::Interval<F>, 3>& iv, const std::array<double, 3>& model,
                                    const float device[3]) {
  return summaryOf<F>(iv, model, device);
}
template judge_lanes::Summary summaryForTest<ref::Format::fp32>(const std::array<ref::Interval32, 3>&,
                                                                const std::array<double, 3>&, const float[3]);
template judge_lanes::Summary summaryForTest<ref::Format::fp16>(const std::array<ref::Interval16, 3>&,
                                                                const std::array<double, 3>&, const float[3]);

Judgement judge(const TermPlan& plan, const VariantKey& key, ref::Format format, const vectors::BrdfInput& input,
                const float device[3]) {
  return format == ref::Format::fp32 ? judgeFormat<ref::Format::fp32>(Output::direct, plan, key, input, device)
                                     : judgeFormat<ref::Format::fp16>(Output::direct, plan, key, input, device);
}

Judgement judgeTerms(const TermPlan& plan, const VariantKey& key, ref::Format format, const vectors::BrdfInput& input,
                     const float device[3]) {
  return format == ref::Format::fp32 ? judgeFormat<ref::Format::fp32>(Output::terms, plan, key, input, device)
                                     : judgeFormat<ref::Format::fp16>(Output::terms, plan, key, input, device);
}

namespace {
void judgeOutputBatch(Output what, const TermPlan& plan, const VariantKey& key, ref::Format format,
                      std::span<const vectors::BrdfInput> inputs, const float* device, size_t stride, Judgement* out) {
  const SetupView view{what, plan, key, false, nullptr};
  if (format == ref::Format::fp32)
    judgeAllIn<ref::Format::fp32>(view, inputs.data(), device, stride, inputs.size(), out);
  else
    judgeAllIn<ref::Format::fp16>(view, inputs.data(), device, stride, inputs.size(), out);
}
}  // namespace

void judgeTermsBatch(const TermPlan& plan, const VariantKey& key, ref::Format format,
                     std::span<const vectors::BrdfInput> inputs, const float* device, size_t stride, Judgement* out) {
  judgeOutputBatch(Output::terms, plan, key, format, inputs, device, stride, out);
}
void judgeBatch(const TermPlan& plan, const VariantKey& key, ref::Format format,
                std::span<const vectors::BrdfInput> inputs, const float* device, size_t stride, Judgement* out) {
  judgeOutputBatch(Output::direct, plan, key, format, inputs, device, stride, out);
}

JudgeSetup judgeSetup(const VariantKey& resolvedKey, ref::Format format, bool equivalentSpellings, bool workflowF0,
                      bool blendSpellings) {
  JudgeSetup s;
  s.key = resolvedKey;
  s.plan = planFor(resolvedKey);
  s.format = format;
  s.workflowF0 = workflowF0;
  if (!equivalentSpellings) return s;
  for (auto& e : brdfgen::equivalentSpellings(resolvedKey))
    s.alternatives.push_back({e.label, e.key, planFor(e.key), e.halfAngleFromL, e.hammonMix, e.cosineMaxZero, e.holds});
  if (!blendSpellings) return s;
  // after the plain ones: a vector one of those admits is credited to it, the narrower claim
  const size_t plain = s.alternatives.size();
  if (ref::hasBlendSpellings(s.plan, s.key)) {
    Spelling b;
    b.label = "blend spellings";
    b.key = s.key;
    b.plan = s.plan;
    b.blends = true;
    s.alternatives.push_back(std::move(b));
  }
  for (size_t a = 0; a < plain; ++a) {
    Spelling b = s.alternatives[a];
    if (!ref::hasBlendSpellings(b.plan, b.key)) continue;
    b.label += " + blend spellings";
    b.blends = true;
    s.alternatives.push_back(std::move(b));
  }
  return s;
}

Judgement judge(const JudgeSetup& s, const vectors::BrdfInput& input, const float device[3]) {
  const SetupView view{Output::direct, s.plan, s.key, s.workflowF0, &s.alternatives};
  return s.format == ref::Format::fp32 ? judgeIn<ref::Format::fp32>(view, input, device)
                                       : judgeIn<ref::Format::fp16>(view, input, device);
}

void judgeBatch(const JudgeSetup& s, std::span<const vectors::BrdfInput> inputs, const float* device, size_t stride,
                Judgement* out) {
  judgeBatchFiltered(s, inputs, device, stride, nullptr, out);  // (no caps: no filter)
}

void judgeBatchFiltered(const JudgeSetup& s, std::span<const vectors::BrdfInput> inputs, const float* device,
                        size_t stride, const double* marginCap, Judgement* out, uint64_t* certified) {
  const SetupView view{Output::direct, s.plan, s.key, s.workflowF0, &s.alternatives};
  if (s.format == ref::Format::fp32)
    judgeAllIn<ref::Format::fp32>(view, inputs.data(), device, stride, inputs.size(), out, marginCap, certified);
  else
    judgeAllIn<ref::Format::fp16>(view, inputs.data(), device, stride, inputs.size(), out, marginCap, certified);
}

std::string unstableTerm(const JudgeSetup& s, const vectors::BrdfInput& input, int spelling) {
  return s.format == ref::Format::fp32 ? unstableTermIn<ref::Format::fp32>(s, input, spelling)
                                       : unstableTermIn<ref::Format::fp16>(s, input, spelling);
}

bool inContract(const vectors::BrdfInput& in, ref::Format format) {
  const double ulp1 = std::ldexp(1.0, 1 - ref::traits(format).digits);
  auto unit = [&](const float* x) {
    const double s = double(x[0]) * x[0] + double(x[1]) * x[1] + double(x[2]) * x[2];
    // |len - 1| = |s - 1| / (len + 1): below 3.9 ULPs of s - 1 it is below 1.96, above 4.1 it is
    // above 2.04 (len within 2.1 ULPs of 1, an ULP 2^-10 at most), far from 2 beyond the square
    // root's rounding: the square root only between
    const double d = std::fabs(s - 1.0);
    if (d <= 3.9 * ulp1) return true;
    if (d >= 4.1 * ulp1) return false;
    const double len = std::sqrt(s);
    return std::fabs(len - 1.0) <= 2 * ulp1;
  };
  auto unitInterval = [](double x) { return x >= 0 && x <= 1; };
  if (!unit(in.n) || !unit(in.v) || !unit(in.l)) return false;
  if (!unitInterval(in.roughness) || !unitInterval(in.metalness)) return false;
  for (int c = 0; c < 3; ++c)
    if (!unitInterval(in.albedo[c]) || !unitInterval(in.f0[c])) return false;
  return true;
}

std::array<double, 3> referenceValue(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput& input) {
  const auto v = evaluate<double>(Output::direct, plan, key, input);
  return {v.x, v.y, v.z};
}

vectors::BrdfInput roundInput(const vectors::BrdfInput& in, ref::Format format) {
  vectors::BrdfInput out = in;
  if (format == ref::Format::fp32) return out;
  float* f = &out.n[0];
  for (uint32_t k = 0; k < vectors::kInputFloats; ++k) f[k] = static_cast<float>(ref::roundNearest(f[k], format));
  return out;
}

}  // namespace brdfgen::conformance
