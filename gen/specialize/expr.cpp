#include "gen/specialize/expr.h"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "gen/emitter.h"

namespace brdfgen::specializer {

using ref::Format;

namespace {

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
      if (eat('+'))
        e = node(Expr::Add, std::move(e), product());
      else if (eat('-'))
        e = node(Expr::Sub, std::move(e), product());
      else
        return e;
    }
  }
  Expr product() {
    Expr e = unary();
    for (;;) {
      if (eat('*'))
        e = node(Expr::Mul, std::move(e), unary());
      else if (eat('/'))
        e = node(Expr::Div, std::move(e), unary());
      else
        return e;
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

}  // namespace

std::optional<Expr> parseExpr(std::string_view text) { return ExprParser(text).parse(); }

namespace {
int precedence(const Expr& e) {
  switch (e.kind) {
    case Expr::Add:
    case Expr::Sub: return 1;
    case Expr::Mul:
    case Expr::Div: return 2;
    case Expr::Neg: return 3;
    default: return 4;
  }
}

}  // namespace

std::string print(const Expr& e) {
  auto child = [&](const Expr& k, bool right) {
    const bool paren = precedence(k) < precedence(e) || (right && precedence(k) == precedence(e));
    return paren ? "(" + print(k) + ")" : print(k);
  };
  switch (e.kind) {
    case Expr::Num:
    case Expr::Var: return e.text;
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

bool substitute(Expr& e, const std::string& name, const Expr& with) {
  if (e.kind == Expr::Var && e.text == name) {
    e = with;
    return true;
  }
  bool any = false;
  for (auto& k : e.kids) any = substitute(k, name, with) || any;
  return any;
}

double inputValue(double v, Format f) { return ref::roundNearest(static_cast<double>(static_cast<float>(v)), f); }

std::string literal(double v, Format f) {
  auto readsBack = [&](const std::string& s) {
    // Through a double straight to the format, or through a 32-bit float first: either way.
    const double back = std::strtod(s.c_str(), nullptr);
    return ref::roundNearest(back, f) == v && ref::roundNearest(static_cast<double>(static_cast<float>(back)), f) == v;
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

}  // namespace brdfgen::specializer
