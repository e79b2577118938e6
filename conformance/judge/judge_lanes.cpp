// The lanes judge's dispatch (judge_lanes.h): compiled for any x86-64, it asks the CPU once
// which width it runs and calls that width's unit (judge_lanes_avx512.cpp, judge_lanes_avx2.cpp,
// both compiled from judge_lanes_impl.h for their instruction sets).
#include "conformance/judge/judge_lanes.h"
#include "conformance/judge/test_hooks.h"

#include <array>
#include <atomic>
#include <cstdlib>
#include <cstring>

#include "model/format.h"

namespace brdfgen::conformance::judge_lanes {

// The two units' entry points (declared as they define them).
#define BRDFGEN_DECLARE_WIDTH(ns)                                                                                  \
  namespace ns {                                                                                                   \
  template <ref::Format F>                                                                                         \
  void intervals(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, bool terms,            \
                 const ref::Spelling& spelling, bool workflowF0, std::array<ref::Interval<F>, 3>* out,             \
                 std::array<double, 3>* model, const float* device, size_t stride, Summary* summary);              \
  template <ref::Format F>                                                                                         \
  void operationForTest(TestOp op, const ref::Interval<F>* a, const ref::Interval<F>* b, ref::Interval<F>* out);   \
  template <ref::Format F>                                                                                         \
  void summarizeForTest(const std::array<ref::Interval<F>, 3>* iv, const std::array<double, 3>* model,             \
                        const float* device, Summary* out);                                                        \
  template <ref::Format F>                                                                                         \
  void blendHull(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in,                        \
                 const ref::Spelling& spelling, bool workflowF0, std::array<ref::Interval<F>, 3>* out);            \
  template <ref::Format F>                                                                                         \
  void certify(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, bool workflowF0,         \
               const float* device, size_t stride, Certificate* out);                                              \
  template <ref::Format F>                                                                                         \
  void bracketsForTest(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, bool workflowF0, \
                       double innerScale, BracketForTest* out);                                                    \
  template <ref::Format F>                                                                                         \
  void bracketPowForTest(const ref::Interval<F>* x, const double* mx, double y, BracketForTest* out);              \
  }
BRDFGEN_DECLARE_WIDTH(w4)
BRDFGEN_DECLARE_WIDTH(w8)
#undef BRDFGEN_DECLARE_WIDTH

namespace {
// The widest width this CPU runs (AVX-512's F, DQ, VL and BW, AVX2 and F16C: the instructions
// the eight- and four-lane units are compiled for).
int widest() {
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512bw"))
    return 8;
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("f16c") ? 4 : 0;
}
// lanes(): the widest, capped by BRDFGEN_LANES (4 or 0; anything else is ignored)
int initial() {
  const int w = widest();
  const char* cap = std::getenv("BRDFGEN_LANES");
  if (cap && std::strcmp(cap, "0") == 0) return 0;
  if (cap && std::strcmp(cap, "4") == 0 && w >= 4) return 4;
  return w;
}
std::atomic<int>& current() {
  static std::atomic<int> width{initial()};
  return width;
}
}  // namespace

int lanes() { return current().load(std::memory_order_relaxed); }
bool available() { return lanes() > 0; }
std::array<int, 2> widthsForTest() {
  const int w = widest();
  return {w, w == 8 ? 4 : 0};
}
int useLanesForTest(int width) { return current().exchange(width); }

template <ref::Format F>
void intervals(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, bool terms,
               const ref::Spelling& spelling, bool workflowF0, std::array<ref::Interval<F>, 3>* out,
               std::array<double, 3>* model, const float* device, size_t stride, Summary* summary) {
  if (lanes() == 8)
    w8::intervals<F>(plan, key, in, terms, spelling, workflowF0, out, model, device, stride, summary);
  else
    w4::intervals<F>(plan, key, in, terms, spelling, workflowF0, out, model, device, stride, summary);
}

template <ref::Format F>
void blendHull(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, const ref::Spelling& spelling,
               bool workflowF0, std::array<ref::Interval<F>, 3>* out) {
  if (lanes() == 8)
    w8::blendHull<F>(plan, key, in, spelling, workflowF0, out);
  else
    w4::blendHull<F>(plan, key, in, spelling, workflowF0, out);
}
template void blendHull<ref::Format::fp32>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*,
                                           const ref::Spelling&, bool,
                                           std::array<ref::Interval<ref::Format::fp32>, 3>*);
template void blendHull<ref::Format::fp16>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*,
                                           const ref::Spelling&, bool,
                                           std::array<ref::Interval<ref::Format::fp16>, 3>*);

template <ref::Format F>
void certify(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, bool workflowF0,
             const float* device, size_t stride, Certificate* out) {
  if (lanes() == 8)
    w8::certify<F>(plan, key, in, workflowF0, device, stride, out);
  else
    w4::certify<F>(plan, key, in, workflowF0, device, stride, out);
}
template void certify<ref::Format::fp32>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*, bool,
                                         const float*, size_t, Certificate*);
template void certify<ref::Format::fp16>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*, bool,
                                         const float*, size_t, Certificate*);

template <ref::Format F>
void bracketsForTest(const TermPlan& plan, const VariantKey& key, const vectors::BrdfInput* in, bool workflowF0,
                     double innerScale, BracketForTest* out) {
  if (lanes() == 8)
    w8::bracketsForTest<F>(plan, key, in, workflowF0, innerScale, out);
  else
    w4::bracketsForTest<F>(plan, key, in, workflowF0, innerScale, out);
}
template void bracketsForTest<ref::Format::fp32>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*, bool,
                                                 double, BracketForTest*);
template void bracketsForTest<ref::Format::fp16>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*, bool,
                                                 double, BracketForTest*);

template <ref::Format F>
void bracketPowForTest(const ref::Interval<F>* x, const double* mx, double y, BracketForTest* out) {
  if (lanes() == 8)
    w8::bracketPowForTest<F>(x, mx, y, out);
  else
    w4::bracketPowForTest<F>(x, mx, y, out);
}
template void bracketPowForTest<ref::Format::fp32>(const ref::Interval<ref::Format::fp32>*, const double*, double,
                                                   BracketForTest*);
template void bracketPowForTest<ref::Format::fp16>(const ref::Interval<ref::Format::fp16>*, const double*, double,
                                                   BracketForTest*);

template <ref::Format F>
void operationForTest(int width, TestOp op, const ref::Interval<F>* a, const ref::Interval<F>* b,
                      ref::Interval<F>* out) {
  if (width == 8)
    w8::operationForTest<F>(op, a, b, out);
  else
    w4::operationForTest<F>(op, a, b, out);
}

template <ref::Format F>
void summarizeForTest(int width, const std::array<ref::Interval<F>, 3>* iv, const std::array<double, 3>* model,
                      const float* device, Summary* out) {
  if (width == 8)
    w8::summarizeForTest<F>(iv, model, device, out);
  else
    w4::summarizeForTest<F>(iv, model, device, out);
}
template void summarizeForTest<ref::Format::fp32>(int, const std::array<ref::Interval<ref::Format::fp32>, 3>*,
                                                  const std::array<double, 3>*, const float*, Summary*);
template void summarizeForTest<ref::Format::fp16>(int, const std::array<ref::Interval<ref::Format::fp16>, 3>*,
                                                  const std::array<double, 3>*, const float*, Summary*);

template void intervals<ref::Format::fp32>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*, bool,
                                           const ref::Spelling&, bool, std::array<ref::Interval<ref::Format::fp32>, 3>*,
                                           std::array<double, 3>*, const float*, size_t, Summary*);
template void intervals<ref::Format::fp16>(const TermPlan&, const VariantKey&, const vectors::BrdfInput*, bool,
                                           const ref::Spelling&, bool, std::array<ref::Interval<ref::Format::fp16>, 3>*,
                                           std::array<double, 3>*, const float*, size_t, Summary*);
template void operationForTest<ref::Format::fp32>(int, TestOp, const ref::Interval<ref::Format::fp32>*,
                                                  const ref::Interval<ref::Format::fp32>*,
                                                  ref::Interval<ref::Format::fp32>*);
template void operationForTest<ref::Format::fp16>(int, TestOp, const ref::Interval<ref::Format::fp16>*,
                                                  const ref::Interval<ref::Format::fp16>*,
                                                  ref::Interval<ref::Format::fp16>*);

}  // namespace brdfgen::conformance::judge_lanes
