// The precision table: every allowance the tolerance model (interval.h) grants, in one place,
// in the shape of the Khronos CTS builtin-precision tests (an exact function plus one
// precision() allowance per builtin): interval.h computes each operation's exact image and
// widens it by precision(op, F), nothing else. From the Vulkan specification, "Precision and
// Operation of SPIR-V Instructions" (core SPIR-V and GLSL.std.450), and WGSL's own columns from
// the WGSL specification. docs/tolerance.md's two tables are this table, row for row and cell for
// cell: conformance/tests/test_precision_table.cpp parses the document and compares it with
// describe() of every row, so the two cannot drift.
//
// The warn tier's looseness (warnLooseness) lives here too: it is the only source of it.
#pragma once
#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "model/format.h"
#include "model/syntax.h"

namespace brdfgen::ref {

// The format a precision computes in.
constexpr Format formatOf(Precision p) { return p == Precision::fp16 ? Format::fp16 : Format::fp32; }

// One row of the table: the operations it covers, as docs/tolerance.md names them.
enum class Op : uint8_t {
  arithmetic,  // x + y, x - y, x * y
  conversion,  // conversions, literals
  exact,       // -x, abs, min, max, clamp
  division,    // x / y
  inversesqrt,
  sqrt,
  exp,  // exp, exp2
  log,  // log, log2
  pow,
  dot,
  length,
  normalize,
  mix,
};
inline constexpr size_t kOpCount = 13;

// What the spec allows for one operation in one format.
struct Allowance {
  enum class Kind : uint8_t {
    correctlyRounded,  // either format neighbour of the exact result
    exact,             // the exact result (a format value already)
    ulps,              // within `ulps + ulpsPerAbsX |x|` ULPs of the exact result (its binade's ULP)
    inherited,         // the precision of the expansion `inheritedFrom`
  };
  Kind kind = Kind::exact;
  double ulps = 0;
  double ulpsPerAbsX = 0;  // exp, exp2: the allowance grows with |x|
  // division: the ULP bound holds for |y| in [2^-divisorLog2, 2^divisorLog2]; outside it nothing does
  int divisorLog2 = 0;
  // log, log2: inside [absoluteFrom, absoluteTo] the bound is the absolute error 2^absoluteLog2 instead
  double absoluteFrom = 0, absoluteTo = 0;
  int absoluteLog2 = 0;
  std::string_view inheritedFrom;
  constexpr double absolute() const {  // 2^absoluteLog2, exactly
    double r = 1;
    for (int i = 0; i < -absoluteLog2; ++i) r /= 2;
    for (int i = 0; i < absoluteLog2; ++i) r *= 2;
    return r;
  }
  constexpr double divisorMax() const {  // 2^divisorLog2
    double r = 1;
    for (int i = 0; i < divisorLog2; ++i) r *= 2;
    return r;
  }
};

struct PrecisionRow {
  Op op;
  std::string_view operations;  // docs/tolerance.md's first column, as written there
  Allowance fp32, fp16;         // Vulkan's rules (GLSL and HLSL through SPIR-V; the GL driver)
  // WGSL's own table (the WGSL specification, "Floating Point Accuracy", concrete f32 / f16
  // expressions), under WGSL's names for the operations: docs/tolerance.md's second table.
  std::string_view wgslOperations;
  Allowance wgsl32, wgsl16;
};

namespace precision_detail {
using K = Allowance::Kind;
constexpr Allowance ofKind(K kind) {
  Allowance a;
  a.kind = kind;
  return a;
}
constexpr Allowance correctlyRounded = ofKind(K::correctlyRounded);
constexpr Allowance exactly = ofKind(K::exact);
constexpr Allowance inherited(std::string_view from) {
  Allowance a = ofKind(K::inherited);
  a.inheritedFrom = from;
  return a;
}
constexpr Allowance ulps(double k, double perAbsX = 0) {
  Allowance a = ofKind(K::ulps);
  a.ulps = k;
  a.ulpsPerAbsX = perAbsX;
  return a;
}
constexpr Allowance division(int divisorLog2) {
  Allowance a = ulps(2.5);
  a.divisorLog2 = divisorLog2;
  return a;
}
constexpr Allowance logarithm(int absoluteLog2) {
  Allowance a = ulps(3);
  a.absoluteFrom = 0.5;
  a.absoluteTo = 2;
  a.absoluteLog2 = absoluteLog2;
  return a;
}
}  // namespace precision_detail

// The table, in docs/tolerance.md's order. Each constant's reason is the spec's table.
inline constexpr std::array<PrecisionRow, kOpCount> kPrecisionTable = [] {
  using namespace precision_detail;
  return std::array<PrecisionRow, kOpCount>{{
      {Op::arithmetic, "`x + y`, `x - y`, `x * y`", correctlyRounded, correctlyRounded, "`x + y`, `x - y`, `x * y`",
       correctlyRounded, correctlyRounded},
      {Op::conversion, "conversions, literals", correctlyRounded, correctlyRounded, "conversions, literals",
       correctlyRounded, correctlyRounded},
      {Op::exact, "`-x`, `abs`, `min`, `max`, `clamp`", exactly, exactly,
       "`-x`, `abs`, `min`, `max`, `clamp`, `saturate`", exactly, exactly},
      // 2.5 ULP for |y| in [2^-126, 2^126] (fp32), [2^-14, 2^14] (fp16); WGSL: the same ranges
      {Op::division, "`x / y`", division(126), division(14), "`x / y`", division(126), division(14)},
      {Op::inversesqrt, "`inversesqrt(x)`", ulps(2), ulps(2), "`inverseSqrt(x)`", ulps(2), ulps(2)},
      {Op::sqrt, "`sqrt(x)`", inherited("`1.0 / inversesqrt(x)`"), inherited("`1.0 / inversesqrt(x)`"), "`sqrt(x)`",
       inherited("`1.0 / inverseSqrt(x)`"), inherited("`1.0 / inverseSqrt(x)`")},
      // 3 + 2|x| ULP (fp32), 1 + 2|x| ULP (fp16); WGSL: the same
      {Op::exp, "`exp(x)`, `exp2(x)`", ulps(3, 2), ulps(1, 2), "`exp(x)`, `exp2(x)`", ulps(3, 2), ulps(1, 2)},
      // 3 ULP outside [0.5, 2]; absolute 2^-21 (fp32) / 2^-7 (fp16) inside; WGSL: the same
      {Op::log, "`log(x)`, `log2(x)`", logarithm(-21), logarithm(-7), "`log(x)`, `log2(x)`", logarithm(-21),
       logarithm(-7)},
      {Op::pow, "`pow(x, y)`", inherited("`exp2(y * log2(x))`"), inherited("`exp2(y * log2(x))`"), "`pow(x, y)`",
       inherited("`exp2(y * log2(x))`"), inherited("`exp2(y * log2(x))`")},
      {Op::dot, "`dot`", inherited("multiply and add"), inherited("multiply and add"), "`dot`",
       inherited("multiply and add"), inherited("multiply and add")},
      {Op::length, "`length(x)`", inherited("`sqrt(dot(x, x))`"), inherited("`sqrt(dot(x, x))`"), "`length(x)`",
       inherited("`sqrt(dot(x, x))`"), inherited("`sqrt(dot(x, x))`")},
      {Op::normalize, "`normalize(x)`", inherited("`x / length(x)`"), inherited("`x / length(x)`"), "`normalize(x)`",
       inherited("`x / length(x)`"), inherited("`x / length(x)`")},
      {Op::mix, "`mix(x, y, a)`", inherited("`x * (1 - a) + y * a`"), inherited("`x * (1 - a) + y * a`"),
       "`mix(x, y, a)`", inherited("`x * (1 - a) + y * a`"), inherited("`x * (1 - a) + y * a`")},
  }};
}();

// precision(op, F): the allowance of `op` in format F (the CTS's precision()).
constexpr const Allowance& precision(Op op, Format f) {
  const PrecisionRow& row = kPrecisionTable[static_cast<size_t>(op)];
  return f == Format::fp16 ? row.fp16 : row.fp32;
}
static_assert(
    [] {
      for (size_t i = 0; i < kOpCount; ++i)
        if (static_cast<size_t>(kPrecisionTable[i].op) != i) return false;
      return true;
    }(),
    "kPrecisionTable is indexed by Op");

// The judge reads one column (precision(op, F), Vulkan's) for every target: that is exact for
// WGSL only while WGSL's allowance equals Vulkan's in every number of every row (the inherited
// rows name the same expansion under WGSL's spelling). The day a row differs this fails the
// build, and the judge must then take the target's column.
constexpr bool sameNumbers(const Allowance& a, const Allowance& b) {
  return a.kind == b.kind && a.ulps == b.ulps && a.ulpsPerAbsX == b.ulpsPerAbsX && a.divisorLog2 == b.divisorLog2 &&
         a.absoluteFrom == b.absoluteFrom && a.absoluteTo == b.absoluteTo && a.absoluteLog2 == b.absoluteLog2;
}
static_assert(
    [] {
      for (const PrecisionRow& r : kPrecisionTable)
        if (!sameNumbers(r.fp32, r.wgsl32) || !sameNumbers(r.fp16, r.wgsl16)) return false;
      return true;
    }(),
    "WGSL's precision table differs from Vulkan's: make the judge read the target's column");

// The cell of docs/tolerance.md's table for an allowance, e.g. "2.5 ULP for \|y\| in
// [2^-126, 2^126]; else unbounded" (a '|' inside a Markdown table cell is written "\|").
inline std::string describe(const Allowance& a) {
  auto num = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return std::string(buf);
  };
  switch (a.kind) {
    case Allowance::Kind::correctlyRounded: return "correctly rounded";
    case Allowance::Kind::exact: return "exact";
    case Allowance::Kind::inherited: return "inherited from " + std::string(a.inheritedFrom);
    case Allowance::Kind::ulps: break;
  }
  std::string s =
      a.ulpsPerAbsX ? "(" + num(a.ulps) + " + " + num(a.ulpsPerAbsX) + "\\|x\\|) ULP" : num(a.ulps) + " ULP";
  if (a.divisorLog2)
    s += " for \\|y\\| in [2^-" + std::to_string(a.divisorLog2) + ", 2^" + std::to_string(a.divisorLog2) +
         "]; else unbounded";
  if (a.absoluteLog2)
    s += " outside [" + num(a.absoluteFrom) + ", " + num(a.absoluteTo) + "]; absolute error 2^" +
         std::to_string(a.absoluteLog2) + " inside";
  return s;
}

// The looseness of the warn tier (see interval.h's LoosenessScope): with looseness k every
// operation may be off by k more ULPs than the spec allows and every ULP allowance is
// multiplied by (1 + k). In fp32, 3: what reassociation or contraction of a few operations
// by an optimizing driver produces; beyond it the shader computes another model. In fp16, 1:
// an fp16 ULP is 2^13 fp32 ULPs, and 3 of them on each of a BRDF's ~40 operations add up to
// percents, the size of a formula error (the Fresnel exponent 5 -> 4 only warned), so the
// tier would stop separating the two (docs/tolerance.md, "Verdicts").
constexpr double warnLooseness(Format f) { return f == Format::fp16 ? 1.0 : 3.0; }

}  // namespace brdfgen::ref
