// The slot expressions of model/terms.def as trees (the specializer's first pass): parsed from
// the neutral vocabulary (numbers, names, calls, + - * /, unary minus), printed back with
// every operation in its original order and association, and the literals a scene's fixed
// inputs become. Text in, text out: conformance/tests/test_specialize_rules.cpp.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/format.h"

namespace brdfgen::specializer {

// The expressions of model/terms.def (neutral vocabulary: numbers, names, calls, + - * /,
// unary minus) parsed into a tree so that a fixed input can be replaced by a literal, a
// clamp the scene never reaches can be taken out, and a slot the scene fixes can be
// evaluated. Printing keeps every operation in its original order and association.
struct Expr {
  enum Kind { Num, Var, Call, Neg, Add, Sub, Mul, Div };
  Kind kind = Num;
  std::string text;  // Num: the literal; Var: the name; Call: the function
  std::vector<Expr> kids;
};

// The tree of a slot expression; nullopt when the text is not one.
std::optional<Expr> parseExpr(std::string_view text);

// The expression as text, parenthesized only where precedence and association need it.
std::string print(const Expr& e);

// Replaces every Var `name` by `with`; true when there was one.
bool substitute(Expr& e, const std::string& name, const Expr& with);

// The value the shader receives for an input the scene fixes: stored as a 32-bit float,
// converted to the include's precision.
double inputValue(double v, ref::Format f);

// A neutral literal for a value of format f: the shortest decimal that reads back (through a
// double, as the front ends parse it) to exactly that value, "0.04" rather than
// "0.03999999910593033".
std::string literal(double v, ref::Format f);
Expr numberExpr(double v, ref::Format f);

}  // namespace brdfgen::specializer
