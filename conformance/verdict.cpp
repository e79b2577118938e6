#include "conformance/verdict.h"

#include <cmath>

#include "conformance/reference/brdf_direct.h"
#include "conformance/reference/interval.h"

namespace brdfgen::conformance {
namespace {

template <class T>
ref::Inputs<T> toInputs(const vectors::BrdfInput& in) {
  auto v3 = [](const float* f) { return ref::Vec3<T>(T(f[0]), T(f[1]), T(f[2])); };
  ref::Inputs<T> r;
  r.n = v3(in.n);
  r.v = v3(in.v);
  r.l = v3(in.l);
  r.albedo = v3(in.albedo);
  r.roughness = T(in.roughness);
  r.metalness = T(in.metalness);
  r.f0 = v3(in.f0);
  return r;
}

// What is judged: brdf_direct itself, or the term probe's (D, G|V, F.x).
enum class Output { direct, terms };

template <class T>
ref::Vec3<T> evaluate(Output what, const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput& in) {
  const auto inputs = toInputs<T>(in);
  return what == Output::direct ? ref::brdf_direct(plan, key, inputs) : ref::brdf_terms(plan, key, inputs);
}

template <ref::Format F>
std::array<ref::Interval<F>, 3> intervalOf(Output what, const TermPlan& plan, const VariantKey& key,
                                           const vectors::BrdfInput& in) {
  const auto out = evaluate<ref::Interval<F>>(what, plan, key, in);
  return {out.x, out.y, out.z};
}

template <ref::Format F>
bool inside(const std::array<ref::Interval<F>, 3>& iv, const float d[3]) {
  for (int c = 0; c < 3; ++c)
    if (!iv[c].contains(d[c])) return false;
  return true;
}

template <ref::Format F>
Judgement judgeIn(Output what, const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput& in,
                  const float d[3]) {
  Judgement j;
  const auto model = evaluate<double>(what, plan, key, in);
  j.reference = {model.x, model.y, model.z};
  const auto iv = intervalOf<F>(what, plan, key, in);
  double mag = 0;
  for (int c = 0; c < 3; ++c) {
    j.device[c] = d[c];
    j.lo[c] = iv[c].lo;
    j.hi[c] = iv[c].hi;
    j.admitsNan[c] = iv[c].nan;
    if (!std::isfinite(j.reference[c])) j.modelNonFinite = true;
    if (!std::isfinite(d[c])) j.deviceNonFinite = true;
    if (iv[c].anything()) j.unbounded = true;
    mag = std::fmax(mag, std::fabs(j.reference[c]));
  }
  const double floor = ref::traits(F).minNormal();
  for (int c = 0; c < 3; ++c) {
    j.relError = std::fmax(j.relError, std::fabs(d[c] - j.reference[c]) / std::fmax(mag, floor));
    j.ulpError = std::fmax(j.ulpError, ref::ulpDistance(d[c], j.reference[c], F));
  }
  if (inside(iv, d)) {
    j.verdict = Verdict::pass;
  } else {
    ref::LoosenessScope loose(warnLooseness(F));
    j.verdict = inside(intervalOf<F>(what, plan, key, in), d) ? Verdict::warn : Verdict::fail;
  }
  return j;
}

}  // namespace

Judgement judge(const TermPlan& plan, const VariantKey& key, ref::Format format,
                const vectors::BrdfInput& input, const float device[3]) {
  return format == ref::Format::fp32 ? judgeIn<ref::Format::fp32>(Output::direct, plan, key, input, device)
                                     : judgeIn<ref::Format::fp16>(Output::direct, plan, key, input, device);
}

Judgement judgeTerms(const TermPlan& plan, const VariantKey& key, ref::Format format,
                     const vectors::BrdfInput& input, const float device[3]) {
  return format == ref::Format::fp32 ? judgeIn<ref::Format::fp32>(Output::terms, plan, key, input, device)
                                     : judgeIn<ref::Format::fp16>(Output::terms, plan, key, input, device);
}

std::array<double, 3> referenceValue(const TermPlan& plan, const VariantKey& key,
                                     const vectors::BrdfInput& input) {
  const auto v = evaluate<double>(Output::direct, plan, key, input);
  return {v.x, v.y, v.z};
}

vectors::BrdfInput roundInput(const vectors::BrdfInput& in, ref::Format format) {
  vectors::BrdfInput out = in;
  if (format == ref::Format::fp32) return out;
  float* f = &out.n[0];
  for (uint32_t k = 0; k < vectors::kInputFloats; ++k)
    f[k] = static_cast<float>(ref::roundNearest(f[k], format));
  return out;
}

}  // namespace brdfgen::conformance
