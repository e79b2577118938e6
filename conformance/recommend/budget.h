// recommend's error budget: bounds on the model error against compare's ground truth
// (conformance/compare/ground_truth.h), each on one lobe, all of which must hold on the domain's
// draws (budgeted(), docs/recommend.md).
//   p99-rel:X[:LOBE]   99th percentile of the relative error (compare's relativeError)
//   mean-rel:X[:LOBE]  its mean
//   max-abs:X[:LOBE]   the largest |x - t| of a channel: radiance for a unit light, radiometric units
// LOBE is total (the default) or specular.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "conformance/compare/model_error.h"

namespace brdfgen::recommend {

enum class Metric { p99Rel, meanRel, maxAbs };
enum class Lobe { total, specular };

struct Bound {
  Metric metric = Metric::p99Rel;
  Lobe lobe = Lobe::total;
  double limit = 0;
  std::string str() const;  // "p99-rel:0.05" (":specular" when it is)
};

// Throws UserError "--budget 'SPEC': problem; the fix" for an unknown metric or lobe, a bound that
// is not a number, negative or not finite.
Bound parseBound(std::string_view spec);

struct Budget {
  std::vector<Bound> bounds;
  bool absolute() const;  // a max-abs bound: radiance in radiometric units
  std::string str() const;
};

double metricValue(const compare::ErrorStats& stats, Metric metric);

// Where a variant's model error exceeds a bound: the category and its value there.
struct Miss {
  std::string bound, category;
  double value = 0, limit = 0;
  // How far over: value / limit, or +inf for a bound of 0 (then `value` orders the misses).
  double ratio() const;
  std::string str() const;  // "p99-rel:0.05 on random: 0.115 (2.3x the bound)"
};

// The categories a budget holds a variant to: the domain's draws (`random`: for a scene, its lights
// and materials; `workflow` on the contract's domain), where the error is a statistic of what a frame
// shows. The stiff categories (a few dozen vectors each at D's peak, at exact grazing, at subnormal
// inputs) are there for stability on the device and are reported, not budgeted: a relative error
// against the long-double truth there measures a corner's convention (at exact grazing the truth is
// 0, pbrt-v4's, while every variant clamps its dots and returns its diffuse lobe: ~3000 for every
// preset alike), and their few vectors would make the budget's percentiles theirs.
bool budgeted(std::string_view category);

// The mean relative error of the total on the first budgeted row (the draws): the Pareto front's
// error axis and the tie-break between keys of one cost.
double drawsMeanError(const compare::ModelError& error);

// Every (bound, budgeted category) over its limit, the worst first.
std::vector<Miss> misses(const Budget& budget, const compare::ModelError& error);

// The worst miss's order: by ratio, then by value (a bound of 0).
bool worse(const Miss& a, const Miss& b);

}  // namespace brdfgen::recommend
