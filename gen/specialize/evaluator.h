// The specializer's folding evaluator: a slot expression's value over the scene's domain in
// format F, as an interval (what any conforming device may compute, model/
// interval.h) and, when every input is a constant, the value a round-to-nearest device
// computes. It takes out, in place, every clamp (the `clamp` rows of model/vocabulary.def:
// max, min, clamp, saturate) whose operand the interval keeps inside the clamp's bounds, and
// records each one; the other functions of reals are folded through the table.
#pragma once
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "gen/specialize/expr.h"
#include "model/format.h"
#include "model/interval.h"
#include "model/vocabulary_check.h"

namespace brdfgen::specializer {

using ref::Format;
using ref::Interval;

// A scalar's value as an interval (what any conforming device may compute, over every input
// of the domain) and, when every input is a constant, the value the device computes with
// each operation rounded to nearest (exact for + - * /, a correctly rounded stand-in for the
// others; either lies inside the interval).
template <Format F>
struct Val {
  Interval<F> iv;
  double step = 0;
  bool constant = false;
};

template <Format F>
double near(double x) {
  return ref::roundNearest(x, F);
}

// The value a device computes with every operation rounded to nearest in F (no flush): + - *
// / exact in double, then rounded; the functions a correctly rounded stand-in; the clamps
// exact; mix and the vector functions through their expansion. The folding evaluator's scalar
// (a Val's step): it defines every word of model/vocabulary.def (the static_assert below).
template <Format F>
struct Stepped {
  double v = 0;
  Stepped(double x) : v(x) {}  // NOLINT: literals convert, as in the shader
  friend Stepped operator+(Stepped a, Stepped b) { return near<F>(a.v + b.v); }
  friend Stepped operator-(Stepped a, Stepped b) { return near<F>(a.v - b.v); }
  friend Stepped operator*(Stepped a, Stepped b) { return near<F>(a.v * b.v); }
  friend Stepped operator/(Stepped a, Stepped b) { return near<F>(a.v / b.v); }
  friend Stepped operator-(Stepped a) { return -a.v; }
  friend Stepped max(Stepped a, Stepped b) { return std::fmax(a.v, b.v); }
  friend Stepped min(Stepped a, Stepped b) { return std::fmin(a.v, b.v); }
  friend Stepped clamp(Stepped x, Stepped lo, Stepped hi) { return std::fmin(std::fmax(x.v, lo.v), hi.v); }
  friend Stepped saturate(Stepped x) { return std::fmin(std::fmax(x.v, 0.0), 1.0); }
  friend Stepped abs(Stepped x) { return near<F>(std::fabs(x.v)); }
  friend Stepped sqrt(Stepped x) { return near<F>(std::sqrt(x.v)); }
  friend Stepped rsqrt(Stepped x) { return near<F>(1.0 / std::sqrt(x.v)); }
  friend Stepped exp(Stepped x) { return near<F>(std::exp(x.v)); }
  friend Stepped exp2(Stepped x) { return near<F>(std::exp2(x.v)); }
  friend Stepped log(Stepped x) { return near<F>(std::log(x.v)); }
  friend Stepped log2(Stepped x) { return near<F>(std::log2(x.v)); }
  friend Stepped pow(Stepped x, Stepped y) { return near<F>(std::pow(x.v, y.v)); }
  // x (1 - a) + y a, as the SPIR-V spec defines mix
  friend Stepped mix(Stepped x, Stepped y, Stepped a) { return x * (Stepped(1.0) - a) + y * a; }
  friend Stepped dot(const ref::Vec3<Stepped>& a, const ref::Vec3<Stepped>& b) {
    return (a.x * b.x + a.y * b.y) + a.z * b.z;
  }
};
static_assert(ref::definesVocabulary<Stepped<Format::fp32>>());
static_assert(ref::definesVocabulary<Stepped<Format::fp16>>());

template <Format F>
Val<F> point(double v) {
  Val<F> r;
  r.step = near<F>(v);
  r.iv = Interval<F>::exact(r.step, r.step);
  r.constant = true;
  return r;
}

struct ClampDrop {
  std::string clamp, operand;
  double lo = 0, hi = 0;
};

template <Format F>
class Evaluator {
 public:
  Evaluator(const std::map<std::string, Val<F>>& env, std::vector<ClampDrop>& drops) : env_(env), drops_(drops) {}

  // Evaluates e; takes out the clamps the interval proves inactive (rewriting e in place).
  std::optional<Val<F>> eval(Expr& e) {
    switch (e.kind) {
      case Expr::Num: {
        Val<F> r;
        const double v = std::strtod(e.text.c_str(), nullptr);
        r.iv = Interval<F>(v);
        r.step = near<F>(v);
        r.constant = true;
        return r;
      }
      case Expr::Var: {
        auto it = env_.find(e.text);
        if (it == env_.end()) return std::nullopt;
        return it->second;
      }
      case Expr::Neg: {
        auto a = eval(e.kids[0]);
        if (!a) return std::nullopt;
        return Val<F>{-a->iv, -a->step, a->constant};
      }
      case Expr::Add:
      case Expr::Sub:
      case Expr::Mul:
      case Expr::Div: {
        auto a = eval(e.kids[0]);
        auto b = eval(e.kids[1]);
        if (!a || !b) return std::nullopt;
        Val<F> r;
        r.constant = a->constant && b->constant;
        switch (e.kind) {
          case Expr::Add:
            r.iv = a->iv + b->iv;
            r.step = near<F>(a->step + b->step);
            break;
          case Expr::Sub:
            r.iv = a->iv - b->iv;
            r.step = near<F>(a->step - b->step);
            break;
          case Expr::Mul:
            r.iv = a->iv * b->iv;
            r.step = near<F>(a->step * b->step);
            break;
          default:
            r.iv = a->iv / b->iv;
            r.step = near<F>(a->step / b->step);
            break;
        }
        return r;
      }
      case Expr::Call: return call(e);
    }
    return std::nullopt;
  }

 private:
  // The calls of the vocabulary (model/vocabulary.def): a clamp row through its take-out rule
  // clamp_<word> below, a function row of reals folded by fold(), every other call (a term
  // function, a vector, a type) not evaluated.
  std::optional<Val<F>> call(Expr& e) {
    const std::string& f = e.text;
    std::vector<Val<F>> a;
    for (auto& k : e.kids) {
      auto v = eval(k);
      if (!v) return std::nullopt;
      a.push_back(*v);
    }
    bool constant = true;
    for (const auto& v : a) constant = constant && v.constant;
    using real = Real;  // the signatures of vocabulary.def, read by fold()
    using real3 = ref::Vec3<Real>;
#define BRDF_WORD(kind, word, signature, ...) BRDF_EVALUATOR_##kind(word, signature)
#define BRDF_EVALUATOR_type(word, signature)
#define BRDF_EVALUATOR_constant(word, signature)
#define BRDF_EVALUATOR_clamp(word, signature) \
  if (f == #word) return clamp_##word(e, a, constant);
#define BRDF_EVALUATOR_function(word, signature)                            \
  if (f == #word)                                                           \
    return fold(Signature<signature>{}, a, constant, [](const auto&... x) { \
      using ref::word;                                                      \
      return word(x...);                                                    \
    });
#include "model/vocabulary.def"
#undef BRDF_WORD
#undef BRDF_EVALUATOR_type
#undef BRDF_EVALUATOR_constant
#undef BRDF_EVALUATOR_clamp
#undef BRDF_EVALUATOR_function
    return std::nullopt;  // a term function or a type: not evaluated
  }

  struct Real {};  // the scalar of a signature
  template <class S>
  struct Signature {};
  // A function of reals: its interval from the word's Interval<F> implementation, its value
  // from Stepped<F>'s (each operation rounded to nearest). Another arity, or a function of
  // vectors: not evaluated.
  template <class R, class... A, class Fn>
  static std::optional<Val<F>> fold(Signature<R(A...)>, const std::vector<Val<F>>& a, bool constant, Fn fn) {
    if constexpr ((std::is_same_v<R, Real> && ... && std::is_same_v<A, Real>)) {
      if (a.size() != sizeof...(A)) return std::nullopt;
      return [&]<size_t... I>(std::index_sequence<I...>) {
        return Val<F>{fn(a[I].iv...), fn(Stepped<F>(a[I].step)...).v, constant};
      }
      (std::index_sequence_for<A...>{});
    } else {
      return std::nullopt;
    }
  }

  // A clamp whose operand the interval keeps inside its bounds is the operand itself. A
  // bound of 0 needs the operand strictly inside, so a -0 can never come out as +0.
  static bool inactiveBelow(const Interval<F>& x, const Interval<F>& lo) {
    return !x.nan && !lo.nan && x.lo >= lo.hi && (lo.hi != 0 || x.lo > 0);
  }
  static bool inactiveAbove(const Interval<F>& x, const Interval<F>& hi) {
    return !x.nan && !hi.nan && x.hi <= hi.lo && (hi.lo != 0 || x.hi < 0);
  }
  std::optional<Val<F>> takeOut(Expr& e, const std::vector<Val<F>>& a, size_t operand) {
    drops_.push_back({print(e), print(e.kids[operand]), a[operand].iv.lo, a[operand].iv.hi});
    Val<F> v = a[operand];
    Expr keep = std::move(e.kids[operand]);
    e = std::move(keep);
    return v;
  }
  std::optional<Val<F>> maxOrMin(Expr& e, const std::vector<Val<F>>& a, bool constant, bool isMax) {
    if (a.size() != 2) return std::nullopt;
    for (size_t x = 0; x < 2; ++x) {
      const size_t c = 1 - x;
      if (!a[c].constant || a[x].constant) continue;
      if (isMax ? inactiveBelow(a[x].iv, a[c].iv) : inactiveAbove(a[x].iv, a[c].iv)) return takeOut(e, a, x);
    }
    return Val<F>{isMax ? ref::max(a[0].iv, a[1].iv) : ref::min(a[0].iv, a[1].iv),
                  isMax ? std::fmax(a[0].step, a[1].step) : std::fmin(a[0].step, a[1].step), constant};
  }
  std::optional<Val<F>> clamp_max(Expr& e, const std::vector<Val<F>>& a, bool constant) {
    return maxOrMin(e, a, constant, true);
  }
  std::optional<Val<F>> clamp_min(Expr& e, const std::vector<Val<F>>& a, bool constant) {
    return maxOrMin(e, a, constant, false);
  }
  std::optional<Val<F>> clamp_clamp(Expr& e, const std::vector<Val<F>>& a, bool constant) {
    if (a.size() != 3) return std::nullopt;
    if (!a[0].constant && a[1].constant && a[2].constant && inactiveBelow(a[0].iv, a[1].iv) &&
        inactiveAbove(a[0].iv, a[2].iv))
      return takeOut(e, a, 0);
    return Val<F>{ref::clamp(a[0].iv, a[1].iv, a[2].iv), std::fmin(std::fmax(a[0].step, a[1].step), a[2].step),
                  constant};
  }
  std::optional<Val<F>> clamp_saturate(Expr& e, const std::vector<Val<F>>& a, bool constant) {
    if (a.size() != 1) return std::nullopt;
    if (!a[0].constant && inactiveBelow(a[0].iv, Interval<F>(0.0)) && inactiveAbove(a[0].iv, Interval<F>(1.0)))
      return takeOut(e, a, 0);
    return Val<F>{ref::saturate(a[0].iv), std::fmin(std::fmax(a[0].step, 0.0), 1.0), constant};
  }

  const std::map<std::string, Val<F>>& env_;
  std::vector<ClampDrop>& drops_;
};

}  // namespace brdfgen::specializer
