#include "gen/specialize.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "conformance/reference/format.h"
#include "conformance/reference/interval.h"
#include "gen/sections.h"
#include "gen/template_store.h"
#include "gen/version.h"

namespace brdfgen {

bool SceneInclude::exact() const {
  for (const auto& r : removed)
    if (!r.exact) return false;
  return true;
}

namespace {

using ref::Format;
using ref::Interval;

// ---- slot expressions as trees -------------------------------------------------------
// The expressions of gen/terms.def (neutral vocabulary: numbers, names, calls, + - * /,
// unary minus) parsed into a tree so that a fixed input can be replaced by a literal, a
// clamp the scene never reaches can be taken out, and a slot the scene fixes can be
// evaluated. Printing keeps every operation in its original order and association.
struct Expr {
  enum Kind { Num, Var, Call, Neg, Add, Sub, Mul, Div };
  Kind kind = Num;
  std::string text;  // Num: the literal; Var: the name; Call: the function
  std::vector<Expr> kids;
};

class ExprParser {
 public:
  explicit ExprParser(std::string_view s) : s_(s) {}
  std::optional<Expr> parse() {
    try {
      Expr e = sum();
      skip();
      if (pos_ != s_.size()) return std::nullopt;
      return e;
    } catch (const Bad&) {
      return std::nullopt;
    }
  }

 private:
  struct Bad {};
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  static Expr node(Expr::Kind k, Expr a, Expr b) {
    Expr e;
    e.kind = k;
    e.kids.push_back(std::move(a));
    e.kids.push_back(std::move(b));
    return e;
  }
  Expr sum() {
    Expr e = product();
    for (;;) {
      if (eat('+')) e = node(Expr::Add, std::move(e), product());
      else if (eat('-')) e = node(Expr::Sub, std::move(e), product());
      else return e;
    }
  }
  Expr product() {
    Expr e = unary();
    for (;;) {
      if (eat('*')) e = node(Expr::Mul, std::move(e), unary());
      else if (eat('/')) e = node(Expr::Div, std::move(e), unary());
      else return e;
    }
  }
  Expr unary() {
    if (eat('-')) {
      Expr e;
      e.kind = Expr::Neg;
      e.kids.push_back(unary());
      return e;
    }
    return primary();
  }
  Expr primary() {
    skip();
    if (eat('(')) {
      Expr e = sum();
      if (!eat(')')) throw Bad{};
      return e;
    }
    if (pos_ >= s_.size()) throw Bad{};
    const char c = s_[pos_];
    const size_t start = pos_;
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      while (pos_ < s_.size()) {
        const char d = s_[pos_];
        if (std::isdigit(static_cast<unsigned char>(d)) || d == '.') {
          ++pos_;
        } else if ((d == 'e' || d == 'E') && pos_ + 1 < s_.size()) {
          ++pos_;
          if (s_[pos_] == '+' || s_[pos_] == '-') ++pos_;
        } else {
          break;
        }
      }
      Expr e;
      e.kind = Expr::Num;
      e.text = std::string(s_.substr(start, pos_ - start));
      return e;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
      Expr e;
      e.text = std::string(s_.substr(start, pos_ - start));
      e.kind = Expr::Var;
      if (eat('(')) {
        e.kind = Expr::Call;
        if (!eat(')')) {
          do e.kids.push_back(sum());
          while (eat(','));
          if (!eat(')')) throw Bad{};
        }
      }
      return e;
    }
    throw Bad{};
  }

  std::string_view s_;
  size_t pos_ = 0;
};

int precedence(const Expr& e) {
  switch (e.kind) {
    case Expr::Add: case Expr::Sub: return 1;
    case Expr::Mul: case Expr::Div: return 2;
    case Expr::Neg: return 3;
    default: return 4;
  }
}

std::string print(const Expr& e) {
  auto child = [&](const Expr& k, bool right) {
    const bool paren = precedence(k) < precedence(e) || (right && precedence(k) == precedence(e));
    return paren ? "(" + print(k) + ")" : print(k);
  };
  switch (e.kind) {
    case Expr::Num: case Expr::Var: return e.text;
    case Expr::Call: {
      std::string out = e.text + "(";
      for (size_t i = 0; i < e.kids.size(); ++i) out += (i ? ", " : "") + print(e.kids[i]);
      return out + ")";
    }
    case Expr::Neg: return "-" + child(e.kids[0], false);
    case Expr::Add: return child(e.kids[0], false) + " + " + child(e.kids[1], true);
    case Expr::Sub: return child(e.kids[0], false) + " - " + child(e.kids[1], true);
    case Expr::Mul: return child(e.kids[0], false) + " * " + child(e.kids[1], true);
    case Expr::Div: return child(e.kids[0], false) + " / " + child(e.kids[1], true);
  }
  return "";
}

// Replaces every Var `name` by `with`; true when there was one.
bool substitute(Expr& e, const std::string& name, const Expr& with) {
  if (e.kind == Expr::Var && e.text == name) {
    e = with;
    return true;
  }
  bool any = false;
  for (auto& k : e.kids) any = substitute(k, name, with) || any;
  return any;
}

// ---- evaluating a slot over the scene's domain -----------------------------------------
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

// ---- the material facts -------------------------------------------------------------------
std::string n(double v) { return formatNumber(v); }
// A bound for display, 4 significant digits rounded outward (down for a lower bound).
std::string show(double v, bool lower) {
  if (v == 0 || !std::isfinite(v)) return fmt::format("{}", v);
  const double unit = std::pow(10.0, std::floor(std::log10(std::fabs(v))) - 3);
  return fmt::format("{:.4g}", (lower ? std::floor(v / unit) : std::ceil(v / unit)) * unit);
}

// The value the shader receives for an input the scene fixes: stored as a 32-bit float,
// converted to the include's precision.
double inputValue(double v, Format f) { return ref::roundNearest(static_cast<double>(static_cast<float>(v)), f); }

// A neutral literal for a value of format f: the shortest decimal that reads back (through a
// double, as the front ends parse it) to exactly that value, "0.04" rather than
// "0.03999999910593033".
std::string literal(double v, Format f) {
  auto readsBack = [&](const std::string& s) {
    // Through a double straight to the format, or through a 32-bit float first: either way.
    const double back = std::strtod(s.c_str(), nullptr);
    return ref::roundNearest(back, f) == v &&
           ref::roundNearest(static_cast<double>(static_cast<float>(back)), f) == v;
  };
  if (!std::isfinite(v) || static_cast<double>(static_cast<float>(v)) != v) return floatLiteralNeutral(v);
  for (int digits = 1; digits <= 9; ++digits) {
    std::string s = fmt::format("{:.{}g}", v, digits);
    if (!readsBack(s) || s.find("e+") != std::string::npos) continue;  // "10.0", not "1e+01"
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
  }
  return floatLiteralNeutral(v);
}

Expr numberExpr(double v, Format f) {
  Expr e;
  e.kind = Expr::Num;
  e.text = literal(v, f);
  return e;
}

// Split terms (templates/split) whose whole result is scaled by the factor (1.0 - metalness),
// written exactly so in their template.
bool scalesByOneMinusMetalness(std::string_view templateName) {
  return templateName == "DiffuseEnergyConserve" || templateName == "DiffuseGltf" ||
         templateName == "DiffuseMetalness";
}
constexpr std::string_view kMetalnessFactor = " * (1.0 - metalness)";

bool isScalarSlot(Slot s) { return s != Slot::F && s != Slot::spec && s != Slot::diffuse; }

std::string templatePathOf(const TermRow& row) {
  return std::string(info(row.axis).family) + "/" + std::string(row.templateName) + ".tmpl";
}

template <Format F>
void foldMaterial(const Scene& scene, const VariantKey& key, const TermPlan& plan, Specialization& spec,
                  std::vector<Removal>& removed, std::vector<std::string>& ignored) {
  const MaterialFacts& m = scene.material;
  const std::string prec = F == Format::fp32 ? "fp32" : "fp16";

  // The diffuse lobe.
  bool metalnessConsumed = false;
  if (const TermRow* split = plan[Slot::diffuse]) {
    const bool known = scalesByOneMinusMetalness(split->templateName);
    std::string lobe = "the diffuse lobe: slots Fd and diffuse";
    for (Slot s : {Slot::Fd, Slot::diffuse})
      if (plan[s] && !plan[s]->templateName.empty()) lobe += ", " + templatePathOf(*plan[s]);
    lobe += "; brdf_direct returns spec";
    auto drop = [&](std::string reason, std::string field, int line) {
      spec.dropped[static_cast<size_t>(Slot::Fd)] = spec.dropped[static_cast<size_t>(Slot::diffuse)] = true;
      removed.push_back({lobe, std::move(reason), std::move(field), line, true});
      ignored.push_back("albedo (no diffuse lobe)");
    };
    if (!m.diffuse) {
      drop("material.diffuse = false: every albedo is black, so diffuse * albedo = 0", "material.diffuse",
           m.diffuseLine);
    } else if (m.metalness && *m.metalness == 1 && known) {
      drop("material.metalness = 1: " + templatePathOf(*split) + " scales the lobe by (1 - metalness) = 0",
           "material.metalness", m.metalnessLine);
      metalnessConsumed = true;
    } else if (m.metalness && *m.metalness == 0 && known) {
      const std::string path = templatePathOf(*split);
      std::string text(templateText(path));
      const size_t at = text.find(kMetalnessFactor);
      if (at != std::string::npos && text.find(kMetalnessFactor, at + 1) == std::string::npos) {
        text.erase(at, kMetalnessFactor.size());
        const size_t eol = text.find('\n');
        text.insert(eol + 1, "// Specialized: the scene fixes metalness = 0, so the factor (1 - metalness) is 1 and is left out.\n");
        spec.templates[path] = text;
        removed.push_back({"the factor (1.0 - metalness) of " + path,
                           "material.metalness = 0: the factor is exactly 1", "material.metalness", m.metalnessLine,
                           true});
        metalnessConsumed = true;
      }
    }
  }
  if (metalnessConsumed) ignored.push_back("metalness (fixed at " + n(*m.metalness) + " by the scene)");

  // Fixed inputs become literals; slots over them are evaluated, clamps checked.
  std::map<std::string, Val<F>> env;
  std::vector<std::pair<std::string, Expr>> literals;
  if (m.roughness.constant()) {
    const double r = inputValue(m.roughness.min, F);
    env["roughness"] = point<F>(r);
    literals.emplace_back("roughness", numberExpr(r, F));
  } else {
    Val<F> range;
    range.iv = Interval<F>::exact(ref::roundDown(m.roughness.min, F), ref::roundUp(m.roughness.max, F));
    env["roughness"] = range;
  }
  if (m.metalness && !metalnessConsumed) {
    const double v = inputValue(*m.metalness, F);
    env["metalness"] = point<F>(v);
    literals.emplace_back("metalness", numberExpr(v, F));
  }
  if (m.f0) {
    Expr f0;
    f0.kind = Expr::Call;
    f0.text = "real3";
    for (double c : *m.f0) f0.kids.push_back(numberExpr(inputValue(c, F), F));
    literals.emplace_back("f0", f0);
  }

  // Evaluated in the warn tier of `check` (ref::warnLooseness: 3 ULPs per operation looser
  // than the spec in fp32, 1 in fp16): a clamp is taken out only with that margin, so
  // reassociation by a driver cannot reach it either.
  ref::LoosenessScope loose(ref::warnLooseness(F));
  std::map<std::string, std::vector<std::string>> usedLiterals;  // input -> slots
  std::vector<std::string> folded;
  for (size_t s = 0; s < kSlotCount; ++s) {
    const TermRow* row = plan.rows[s];
    if (!row || spec.dropped[s]) continue;
    const Slot slot = static_cast<Slot>(s);
    std::string text(row->expression);
    if (auto p = key[row->axis].param) {
      const std::string lit = "(" + floatLiteralNeutral(*p) + ")";
      for (size_t i = text.find("param"); i != text.npos; i = text.find("param", i + lit.size()))
        text.replace(i, 5, lit);
    }
    auto tree = ExprParser(text).parse();
    if (!tree) continue;
    bool changed = false;
    for (const auto& [input, literal] : literals)
      if (substitute(*tree, input, literal)) {
        changed = true;
        usedLiterals[input].push_back(std::string(name(slot)));
      }
    std::vector<ClampDrop> drops;
    auto value = Evaluator<F>(env, drops).eval(*tree);
    const double k = ref::warnLooseness(F);
    const std::string looser = fmt::format("{} ULP{} looser", k, k == 1 ? "" : "s");
    for (const auto& d : drops) {
      removed.push_back({"the clamp " + d.clamp + " of slot " + std::string(name(slot)) + " (" +
                             std::string(info(row->axis).name) + "=" + key[row->axis].value + ")",
                         "material.roughness in [" + n(m.roughness.min) + ", " + n(m.roughness.max) + "]: " +
                             d.operand + " stays in [" + show(d.lo, true) + ", " + show(d.hi, false) + "] on every conforming " +
                             prec + " device (interval model, " + looser + " than the spec), so the clamp never acts",
                         "material.roughness", m.roughnessLine, true});
      changed = true;
    }
    if (value && value->constant && isScalarSlot(slot) && tree->kind != Expr::Num) {
      *tree = numberExpr(value->step, F);
      folded.push_back(std::string(name(slot)) + " = " + tree->text);
      changed = true;
    }
    if (value) env[std::string(name(slot))] = *value;
    if (changed) spec.expressions[s] = print(*tree);
  }
  auto slotsOf = [&](const std::string& input) {
    std::string out;
    for (const auto& s : usedLiterals[input]) out += (out.empty() ? "" : ", ") + s;
    return out;
  };
  if (m.roughness.constant() && !usedLiterals["roughness"].empty()) {
    std::string part = "input roughness: the literal " + literal(inputValue(m.roughness.min, F), F) +
                       " in slot " + slotsOf("roughness");
    if (!folded.empty()) {
      part += "; slots folded to literals:";
      for (size_t i = 0; i < folded.size(); ++i) part += (i ? ", " : " ") + folded[i];
    }
    removed.push_back({part, "material.roughness = " + n(m.roughness.min) + " (constant)", "material.roughness",
                       m.roughnessLine, false});
    ignored.push_back("roughness (fixed at " + n(m.roughness.min) + " by the scene)");
  }
  if (m.metalness && !metalnessConsumed && !usedLiterals["metalness"].empty()) {
    removed.push_back({"input metalness: the literal " + literal(inputValue(*m.metalness, F), F) +
                           " in slot " + slotsOf("metalness"),
                       "material.metalness = " + n(*m.metalness), "material.metalness", m.metalnessLine, false});
    ignored.push_back("metalness (fixed at " + n(*m.metalness) + " by the scene)");
  }
  if (m.f0 && !usedLiterals["f0"].empty()) {
    const auto& f = *m.f0;
    removed.push_back({"input f0: the literal real3(" + literal(inputValue(f[0], F), F) + ", " +
                           literal(inputValue(f[1], F), F) + ", " + literal(inputValue(f[2], F), F) +
                           ") in slot " + slotsOf("f0"),
                       "material.f0 = (" + n(f[0]) + ", " + n(f[1]) + ", " + n(f[2]) + ")", "material.f0", m.f0Line,
                       false});
    ignored.push_back("f0 (fixed by the scene)");
  }
}

// ---- the lights and brdf_shade --------------------------------------------------------------
constexpr std::array<std::string_view, 5> kLightFunctions = {"Falloff_Distance", "Falloff_Spot", "Light_Directional",
                                                             "Light_Point", "Light_Spot"};

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Replaces whole words.
std::string replaceWord(std::string text, std::string_view word, std::string_view with) {
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at)) {
    const bool start = at == 0 || !isWordChar(text[at - 1]);
    const bool end = at + word.size() >= text.size() || !isWordChar(text[at + word.size()]);
    if (start && end) {
      text.replace(at, word.size(), with);
      at += with.size();
    } else {
      at += word.size();
    }
  }
  return text;
}

// Neutral text of the light templates and brdf_shade.tmpl to target text: the light
// functions get their brdf_ names, the 32-bit types (f32x3, f32x4: brdf_Light and position
// stay 32-bit in every precision) their spelling, then the Syntax spells the rest, and the
// 32-bit literals (brdf_RAW_<i>_ markers) go in last so no precision suffix reaches them.
class TailWriter {
 public:
  explicit TailWriter(const Syntax& syntax) : syntax_(syntax) {}
  std::string raw(std::string text) {
    raws_.push_back(std::move(text));
    return "brdf_RAW_" + std::to_string(raws_.size() - 1) + "_";
  }
  std::string f32(std::string_view type) const {
    const bool glsl = syntax_.language() == Language::glsl;
    if (type == "f32x3") return glsl ? "vec3" : "float3";
    if (type == "f32x4") return glsl ? "vec4" : "float4";
    return "float";
  }
  std::string finish(std::string text) const {
    for (std::string_view f : kLightFunctions) text = replaceWord(text, f, "brdf_" + std::string(f));
    for (std::string_view t : {"f32x3", "f32x4"}) text = replaceWord(text, t, f32(t));
    text = spell(text, syntax_);
    for (size_t i = raws_.size(); i-- > 0;) text = replaceWord(text, "brdf_RAW_" + std::to_string(i) + "_", raws_[i]);
    return text;
  }

 private:
  const Syntax& syntax_;
  std::vector<std::string> raws_;
};

// brdf_shade.tmpl's sections are named flags and values (gen/sections.h); values may span lines.
std::string expandShade(std::string_view text, const std::map<std::string, bool>& flags,
                        const std::map<std::string, std::string>& values) {
  return expandSections(
      text, [&](std::string_view n) { return flags.at(std::string(n)); },
      [&](std::string_view n) { return values.at(std::string(n)); },
      [](std::string_view expanded, std::string_view line) {
        // A placeholder alone on its line that expands to nothing leaves no blank line.
        return expanded == "\n" && line != "\n" ? std::string() : std::string(expanded);
      });
}

std::string lightLabel(const Scene& scene, const SceneLight& l) {
  const size_t index = static_cast<size_t>(&l - scene.lights.data());
  return "lights[" + std::to_string(index) + "]";
}

struct Tail {
  std::string text;
  std::vector<std::string> templates;
  ShadeInterface shade;
};

Tail buildShade(const Scene& scene, const Syntax& syntax, bool specialize, std::vector<Removal>& removed) {
  const Format F = ref::formatOf(syntax.precision());
  TailWriter w(syntax);
  Tail tail;
  tail.shade.generic = !specialize;
  std::array<bool, kLightTypeCount> has{};
  for (LightType t : {LightType::directional, LightType::point, LightType::spot})
    has[static_cast<size_t>(t)] = !specialize || scene.count(t) > 0;
  const bool dir = has[0], pointOrSpot = has[1] || has[2], spot = has[2];
  const int firstLine = scene.lights.empty() ? 0 : scene.lights.front().line;

  std::vector<std::string_view> functions;
  if (pointOrSpot) functions.push_back("Falloff_Distance");
  if (spot) functions.push_back("Falloff_Spot");
  if (dir) functions.push_back("Light_Directional");
  if (pointOrSpot) functions.push_back("Light_Point");
  if (spot) functions.push_back("Light_Spot");
  std::string text;
  for (std::string_view f : functions) {
    const std::string path = "lights/" + std::string(f) + ".tmpl";
    text += "\n" + std::string(templateText(path));
    tail.templates.push_back(path);
  }
  if (specialize) {
    if (!dir)
      removed.push_back({"directional lights: lights/Light_Directional.tmpl", "the scene has no directional lights",
                         "lights", firstLine, true});
    if (!pointOrSpot)
      removed.push_back({"point lights: lights/Light_Point.tmpl, lights/Falloff_Distance.tmpl",
                         "the scene has no point or spot lights", "lights", firstLine, true});
    if (!spot)
      removed.push_back({"spot lights: lights/Light_Spot.tmpl, lights/Falloff_Spot.tmpl",
                         "the scene has no spot lights", "lights", firstLine, true});
  }

  // How each type reads a brdf_Light `L`, and how a fixed light spells the same numbers.
  auto call = [&](LightType t, const std::string& L) {
    const std::string toLight = "real3(" + L + ".positionOrDirection_type.xyz - position)";
    const std::string color = "real3(" + L + ".color_intensity.xyz)", intensity = "real(" + L + ".color_intensity.w)";
    switch (t) {
      case LightType::directional:
        return "Light_Directional(real3(" + L + ".positionOrDirection_type.xyz), " + color + ", " + intensity + ", l)";
      case LightType::point:
        return "Light_Point(" + toLight + ", " + color + ", " + intensity + ", real(" + L + ".direction_range.w), l)";
      case LightType::spot:
        return "Light_Spot(" + toLight + ", real3(" + L + ".direction_range.xyz), " + color + ", " + intensity +
               ", real(" + L + ".direction_range.w), real(" + L + ".cone.x), real(" + L + ".cone.y), l)";
    }
    return std::string();
  };
  auto lit = [&](double v) { return literal(inputValue(v, F), F); };
  auto lit3 = [&](const std::array<double, 3>& v) {
    return "real3(" + lit(v[0]) + ", " + lit(v[1]) + ", " + lit(v[2]) + ")";
  };
  auto fixedCall = [&](const SceneLight& l) {
    // The position stays 32-bit: a literal of the 32-bit type, spelled without a suffix.
    auto toLightOf = [&] {
      return "real3(" +
             w.raw(w.f32("f32x3") + "(" + literal(l.position[0], Format::fp32) + ", " +
                   literal(l.position[1], Format::fp32) + ", " + literal(l.position[2], Format::fp32) + ")") +
             " - position)";
    };
    switch (l.type) {
      case LightType::directional:
        return "Light_Directional(" + lit3(l.direction) + ", " + lit3(l.color) + ", " + lit(l.intensity) + ", l)";
      case LightType::point:
        return "Light_Point(" + toLightOf() + ", " + lit3(l.color) + ", " + lit(l.intensity) + ", " + lit(l.range) + ", l)";
      case LightType::spot:
        return "Light_Spot(" + toLightOf() + ", " + lit3(l.direction) + ", " + lit3(l.color) + ", " + lit(l.intensity) +
               ", " + lit(l.range) + ", " + lit(l.cosInner) + ", " + lit(l.cosOuter) + ", l)";
    }
    return std::string();
  };
  const std::string accumulate = "sum += brdf_direct(n, v, l, albedo, roughness, metalness, f0) * radiance;\n";

  std::string params, doc, body;
  const char* loopVar[] = {"i", "j", "k"};
  if (!specialize) {
    params = ", brdf_Light lights[BRDF_MAX_LIGHTS], uint directionalCount, uint pointCount, uint spotCount";
    doc = "// Lights: lights[0 .. directionalCount - 1] are directional, the next pointCount point lights, the\n"
          "// next spotCount spot lights (sorted by type), with directionalCount + pointCount + spotCount <=\n"
          "// BRDF_MAX_LIGHTS.\n";
    const std::string offset[] = {"", "directionalCount + ", "directionalCount + pointCount + "};
    const char* countName[] = {"directionalCount", "pointCount", "spotCount"};
    for (LightType t : {LightType::directional, LightType::point, LightType::spot}) {
      const size_t ti = static_cast<size_t>(t);
      const std::string var = loopVar[ti], L = std::string(name(t)) + "Light";
      body += "    for (uint " + var + " = 0u; " + var + " < " + countName[ti] + "; ++" + var + ")\n    {\n";
      body += "        brdf_Light " + L + " = lights[" + offset[ti] + var + "];\n";
      body += "        radiance = " + call(t, L) + ";\n        " + accumulate + "    }\n";
    }
  } else {
    std::string arrays;
    for (LightType t : {LightType::directional, LightType::point, LightType::spot}) {
      const size_t ti = static_cast<size_t>(t);
      // Fixed lights first, then the run-time ones (orderedLights()).
      for (const SceneLight& l : scene.lights) {
        if (l.type != t || !l.fixed) continue;
        body += "    // " + lightLabel(scene, l) + " (scene line " + std::to_string(l.line) + "): " +
                std::string(name(t)) + " light, fixed\n";
        body += "    radiance = " + fixedCall(l) + ";\n    " + accumulate;
      }
      const int runtime = scene.runtimeCount(t);
      tail.shade.arrays[ti] = runtime;
      if (runtime == 0) continue;
      const std::string array = std::string(name(t)) + "Lights", var = loopVar[ti];
      const std::string L = std::string(name(t)) + "Light";
      params += ", brdf_Light " + array + "[" + std::to_string(runtime) + "]";
      arrays += (arrays.empty() ? "" : ", ") + std::to_string(runtime) + " " + std::string(name(t));
      std::string from;
      for (const SceneLight& l : scene.lights)
        if (l.type == t && !l.fixed) from += (from.empty() ? "" : ", ") + lightLabel(scene, l) + " at line " + std::to_string(l.line);
      doc += "// " + array + ": the scene's " + std::to_string(runtime) + " " + std::string(name(t)) + " light" +
             (runtime == 1 ? "" : "s") + " passed at run time: " + from + ".\n";
      body += "    // " + array + ": " + from + "\n";
      body += "    for (uint " + var + " = 0u; " + var + " < " + std::to_string(runtime) + "u; ++" + var + ")\n    {\n";
      body += "        brdf_Light " + L + " = " + array + "[" + var + "];\n";
      body += "        radiance = " + call(t, L) + ";\n        " + accumulate + "    }\n";
    }
    const bool anyRuntime = !params.empty();
    if (!anyRuntime) {
      doc = "// Lights: every light of the scene is fixed and folded in below; brdf_shade takes none.\n";
      removed.push_back({"the brdf_Light struct and brdf_shade's light parameters",
                         "every light of the scene gives all its parameters", "lights", firstLine, true});
    } else {
      removed.push_back({"the type-sorted light array, its three counts and BRDF_MAX_LIGHTS: brdf_shade takes one "
                         "array per type (" + arrays + ")",
                         "the scene fixes how many lights of each type it has", "lights", firstLine, true});
    }
    for (const SceneLight& l : scene.lights)
      if (l.fixed)
        removed.push_back({"run-time parameters of " + lightLabel(scene, l) + " (a " + std::string(name(l.type)) +
                               " light): folded in as literals",
                           lightLabel(scene, l) + " gives every parameter", lightLabel(scene, l), l.line, false});
  }
  if (!doc.empty() && doc.back() == '\n') doc.pop_back();
  if (!body.empty() && body.back() == '\n') body.pop_back();
  const bool structNeeded = !specialize || !params.empty();
  std::string shadeText = expandShade(templateText("brdf_shade.tmpl"), {{"struct", structNeeded}, {"generic", !specialize}},
                                      {{"doc", doc}, {"params", params}, {"lights", body}});
  tail.templates.push_back("brdf_shade.tmpl");
  text += shadeText;
  tail.text = w.finish(text);
  tail.shade.signature = w.finish(
      "real3 brdf_shade(real3 n, real3 v, f32x3 position, real3 albedo, real roughness, real metalness, real3 f0" +
      params + ")");
  return tail;
}

}  // namespace

SceneInclude emitScene(const Scene& scene, Language lang, Precision precision, bool specialize) {
  SceneInclude inc;
  inc.lang = lang;
  inc.precision = precision;
  inc.specialized = specialize;
  inc.key = resolvedFor(scene.key, precision);
  const Syntax syntax(lang, precision);
  const TermPlan plan = planFor(inc.key);

  Specialization spec;
  spec.command = "--scene " + scene.path + (specialize ? "" : " --no-specialize");
  std::vector<std::string> ignored;
  if (specialize) {
    if (precision == Precision::fp16)
      foldMaterial<Format::fp16>(scene, inc.key, plan, spec, inc.removed, ignored);
    else
      foldMaterial<Format::fp32>(scene, inc.key, plan, spec, inc.removed, ignored);
  }
  Tail tail = buildShade(scene, syntax, specialize, inc.removed);
  spec.tail = tail.text;
  spec.tailTemplates = tail.templates;
  inc.shade = tail.shade;

  spec.notes.push_back("scene: " + scene.path + ": " + describe(scene));
  if (!specialize) {
    spec.notes.push_back("not specialized: every light type, every light passed at run time (--no-specialize)");
  } else {
    spec.notes.push_back("specialized for the scene; left out or folded (emit --manifest lists the same):");
    for (const Removal& r : inc.removed) spec.notes.push_back("  - " + r.part + ": " + r.reason);
    if (!ignored.empty()) {
      std::string list;
      for (const auto& i : ignored) list += (list.empty() ? "" : ", ") + i;
      spec.notes.push_back("brdf_direct and brdf_shade ignore: " + list);
    }
  }
  std::string args;
  if (inc.shade.generic) {
    args = ", lights, directionalCount, pointCount, spotCount";
  } else {
    for (LightType t : {LightType::directional, LightType::point, LightType::spot})
      if (inc.shade.arrays[static_cast<size_t>(t)] > 0) args += ", " + std::string(name(t)) + "Lights";
  }
  const bool half = precision == Precision::fp16;
  spec.entryPoints = {
      "Entry points: brdf_shade(n, v, position, albedo, roughness, metalness, f0" + args +
          ") for the scene's lights (declared at the end, with the brdf_Light layout where it takes lights);",
      "  brdf_direct(n, v, l, albedo, roughness, metalness, f0) for one light of unit radiance. All " +
          std::string(half ? "16-bit" : "32-bit") + " floats" +
          (half ? " except position and brdf_Light (32-bit)." : "."),
  };
  EmitOptions options{lang, precision, scene.presetName, spec};
  inc.emitted = emitInclude(scene.key, options);
  return inc;
}

std::string manifestJson(const Scene& scene, const SceneInclude& inc, const std::string& output) {
  nlohmann::ordered_json j;
  j["generator"] = "brdfgen " + std::string(kVersion);
  j["scene"] = scene.path;
  j["description"] = describe(scene);
  j["output"] = output.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(output);
  j["variant"] = inc.key.str();
  j["preset"] = scene.presetName.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(scene.presetName);
  j["lang"] = std::string(name(inc.lang));
  j["precision"] = std::string(name(inc.precision));
  j["specialized"] = inc.specialized;
  j["exact"] = inc.exact();
  j["entry_point"] = inc.shade.signature;
  auto lights = nlohmann::ordered_json::array();
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const SceneLight& l = scene.lights[i];
    lights.push_back({{"index", i}, {"type", std::string(name(l.type))}, {"count", l.count}, {"fixed", l.fixed},
                      {"line", l.line}});
  }
  j["lights"] = lights;
  j["templates"] = inc.emitted.templates;
  auto removed = nlohmann::ordered_json::array();
  for (const Removal& r : inc.removed)
    removed.push_back({{"part", r.part}, {"reason", r.reason}, {"field", r.field}, {"line", r.line}, {"exact", r.exact}});
  j["removed"] = removed;
  return j.dump(2) + "\n";
}

}  // namespace brdfgen
