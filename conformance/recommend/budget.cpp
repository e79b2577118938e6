#include "conformance/recommend/budget.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "model/error.h"

namespace brdfgen::recommend {
namespace {

constexpr const char* kForm = "write METRIC:BOUND[:LOBE], e.g. p99-rel:0.05 or max-abs:0.001:specular";

std::string_view metricName(Metric m) {
  switch (m) {
    case Metric::p99Rel: return "p99-rel";
    case Metric::meanRel: return "mean-rel";
    case Metric::maxAbs: return "max-abs";
  }
  return "";
}

}  // namespace

std::string Bound::str() const {
  return fmt::format("{}:{}{}", metricName(metric), formatNumber(limit), lobe == Lobe::specular ? ":specular" : "");
}

Bound parseBound(std::string_view spec) {
  auto fail = [&](const std::string& problem) {
    throw UserError(fmt::format("--budget '{}': {}; {}", spec, problem, kForm));
  };
  std::vector<std::string_view> parts;
  for (size_t pos = 0;;) {
    const size_t colon = spec.find(':', pos);
    parts.push_back(spec.substr(pos, colon == spec.npos ? spec.npos : colon - pos));
    if (colon == spec.npos) break;
    pos = colon + 1;
  }
  if (parts.size() < 2 || parts.size() > 3) fail("expected a metric and a bound");
  Bound b;
  if (parts[0] == "p99-rel")
    b.metric = Metric::p99Rel;
  else if (parts[0] == "mean-rel")
    b.metric = Metric::meanRel;
  else if (parts[0] == "max-abs")
    b.metric = Metric::maxAbs;
  else
    fail(fmt::format("unknown metric '{}' (metrics are p99-rel, mean-rel, max-abs)", parts[0]));
  const std::string_view number = parts[1];
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), b.limit);
  if (number.empty() || ec != std::errc() || end != number.data() + number.size())
    fail(fmt::format("the bound '{}' is not a number", number));
  if (!std::isfinite(b.limit) || b.limit < 0) fail(fmt::format("the bound {} must be finite and >= 0", number));
  if (parts.size() == 3) {
    if (parts[2] == "total")
      b.lobe = Lobe::total;
    else if (parts[2] == "specular")
      b.lobe = Lobe::specular;
    else
      fail(fmt::format("unknown lobe '{}' (lobes are total, specular)", parts[2]));
  }
  return b;
}

bool Budget::absolute() const {
  return std::any_of(bounds.begin(), bounds.end(), [](const Bound& b) { return b.metric == Metric::maxAbs; });
}

std::string Budget::str() const {
  std::string s;
  for (const Bound& b : bounds) s += (s.empty() ? "" : ", ") + b.str();
  return s;
}

double metricValue(const compare::ErrorStats& stats, Metric metric) {
  switch (metric) {
    case Metric::p99Rel: return stats.p99;
    case Metric::meanRel: return stats.mean;
    case Metric::maxAbs: return stats.maxAbs;
  }
  return 0;
}

double Miss::ratio() const { return limit > 0 ? value / limit : INFINITY; }

std::string Miss::str() const {
  return limit > 0 ? fmt::format("{} on {}: {:.3g} ({:.3g}x the bound)", bound, category, value, ratio())
                   : fmt::format("{} on {}: {:.3g}", bound, category, value);
}

bool budgeted(std::string_view category) { return category == "random" || category == "workflow"; }

double drawsMeanError(const compare::ModelError& error) {
  for (const compare::ErrorStats& s : error.total)
    if (budgeted(s.category)) return s.mean;
  return error.totalAll().mean;
}

std::vector<Miss> misses(const Budget& budget, const compare::ModelError& error) {
  std::vector<Miss> out;
  for (const Bound& b : budget.bounds)
    for (const compare::ErrorStats& s : b.lobe == Lobe::total ? error.total : error.specular) {
      if (!budgeted(s.category) || s.measured == 0) continue;
      const double v = metricValue(s, b.metric);
      if (v > b.limit) out.push_back({b.str(), s.category, v, b.limit});
    }
  std::stable_sort(out.begin(), out.end(), [](const Miss& a, const Miss& b) { return worse(a, b); });
  return out;
}

bool worse(const Miss& a, const Miss& b) {
  if (a.ratio() != b.ratio()) return a.ratio() > b.ratio();
  return a.value > b.value;
}

}  // namespace brdfgen::recommend
