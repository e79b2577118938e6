// The specializer's folding evaluator: a slot expression's value over the scene's domain in
// format F, as an interval (what any conforming device may compute, model/
// interval.h) and, when every input is a constant, the value a round-to-nearest device
// computes. It takes out, in place, every clamp (max, min, clamp, saturate) whose operand the
// interval keeps inside the clamp's bounds, and records each one.
#pragma once
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "model/format.h"
#include "model/interval.h"
#include "gen/specialize/expr.h"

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
      case Expr::Add: case Expr::Sub: case Expr::Mul: case Expr::Div: {
        auto a = eval(e.kids[0]);
        auto b = eval(e.kids[1]);
        if (!a || !b) return std::nullopt;
        Val<F> r;
        r.constant = a->constant && b->constant;
        switch (e.kind) {
          case Expr::Add: r.iv = a->iv + b->iv; r.step = near<F>(a->step + b->step); break;
          case Expr::Sub: r.iv = a->iv - b->iv; r.step = near<F>(a->step - b->step); break;
          case Expr::Mul: r.iv = a->iv * b->iv; r.step = near<F>(a->step * b->step); break;
          default: r.iv = a->iv / b->iv; r.step = near<F>(a->step / b->step); break;
        }
        return r;
      }
      case Expr::Call: return call(e);
    }
    return std::nullopt;
  }

 private:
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
    auto unary = [&](auto ivf, auto df) -> std::optional<Val<F>> {
      if (a.size() != 1) return std::nullopt;
      return Val<F>{ivf(a[0].iv), near<F>(df(a[0].step)), constant};
    };
    // A clamp whose operand the interval keeps inside its bounds is the operand itself. A
    // bound of 0 needs the operand strictly inside, so a -0 can never come out as +0.
    auto inactiveBelow = [](const Interval<F>& x, const Interval<F>& lo) {
      return !x.nan && !lo.nan && x.lo >= lo.hi && (lo.hi != 0 || x.lo > 0);
    };
    auto inactiveAbove = [](const Interval<F>& x, const Interval<F>& hi) {
      return !x.nan && !hi.nan && x.hi <= hi.lo && (hi.lo != 0 || x.hi < 0);
    };
    auto takeOut = [&](size_t operand) -> std::optional<Val<F>> {
      drops_.push_back({print(e), print(e.kids[operand]), a[operand].iv.lo, a[operand].iv.hi});
      Val<F> v = a[operand];
      Expr keep = std::move(e.kids[operand]);
      e = std::move(keep);
      return v;
    };
    if ((f == "max" || f == "min") && a.size() == 2) {
      const bool isMax = f == "max";
      for (size_t x = 0; x < 2; ++x) {
        const size_t c = 1 - x;
        if (!a[c].constant || a[x].constant) continue;
        if (isMax ? inactiveBelow(a[x].iv, a[c].iv) : inactiveAbove(a[x].iv, a[c].iv)) return takeOut(x);
      }
      return Val<F>{isMax ? ref::max(a[0].iv, a[1].iv) : ref::min(a[0].iv, a[1].iv),
                    isMax ? std::fmax(a[0].step, a[1].step) : std::fmin(a[0].step, a[1].step), constant};
    }
    if (f == "clamp" && a.size() == 3) {
      if (!a[0].constant && a[1].constant && a[2].constant && inactiveBelow(a[0].iv, a[1].iv) &&
          inactiveAbove(a[0].iv, a[2].iv))
        return takeOut(0);
      return Val<F>{ref::clamp(a[0].iv, a[1].iv, a[2].iv), std::fmin(std::fmax(a[0].step, a[1].step), a[2].step),
                    constant};
    }
    if (f == "saturate" && a.size() == 1) {
      if (!a[0].constant && inactiveBelow(a[0].iv, Interval<F>(0.0)) && inactiveAbove(a[0].iv, Interval<F>(1.0)))
        return takeOut(0);
      return Val<F>{ref::saturate(a[0].iv), std::fmin(std::fmax(a[0].step, 0.0), 1.0), constant};
    }
    if (f == "abs") return unary([](auto x) { return ref::abs(x); }, [](double x) { return std::fabs(x); });
    if (f == "sqrt") return unary([](auto x) { return ref::sqrt(x); }, [](double x) { return std::sqrt(x); });
    if (f == "rsqrt") return unary([](auto x) { return ref::rsqrt(x); }, [](double x) { return 1.0 / std::sqrt(x); });
    if (f == "exp") return unary([](auto x) { return ref::exp(x); }, [](double x) { return std::exp(x); });
    if (f == "exp2") return unary([](auto x) { return ref::exp2(x); }, [](double x) { return std::exp2(x); });
    if (f == "log") return unary([](auto x) { return ref::log(x); }, [](double x) { return std::log(x); });
    if (f == "log2") return unary([](auto x) { return ref::log2(x); }, [](double x) { return std::log2(x); });
    if (f == "pow" && a.size() == 2)
      return Val<F>{ref::pow(a[0].iv, a[1].iv), near<F>(std::pow(a[0].step, a[1].step)), constant};
    if (f == "mix" && a.size() == 3) {
      const double t = a[2].step;
      return Val<F>{ref::mix(a[0].iv, a[1].iv, a[2].iv),
                    near<F>(near<F>(a[0].step * near<F>(1.0 - t)) + near<F>(a[1].step * t)), constant};
    }
    return std::nullopt;  // a term function or a vector: not evaluated
  }

  const std::map<std::string, Val<F>>& env_;
  std::vector<ClampDrop>& drops_;
};

}  // namespace brdfgen::specializer
