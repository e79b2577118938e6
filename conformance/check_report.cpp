#include "conformance/check_report.h"

#include <fmt/format.h>

#include <cmath>

#include "conformance/reference/format.h"

namespace brdfgen::conformance {
namespace {

std::string row(const CategoryTally& t) {
  return fmt::format("  {:<18} {:>9} {:>9} {:>6} {:>6} {:>8} {:>8} {:>9} {:>10.3g} {:>10.3g} {:>9.1f}\n",
                     t.category, t.vectors, t.pass, t.warn, t.fail, t.deviceNonFinite, t.modelNonFinite,
                     t.unbounded, t.maxRelError, t.meanRelError(), t.maxUlpError);
}

std::string vec(const float* f) { return fmt::format("({:a}, {:a}, {:a})", f[0], f[1], f[2]); }

}  // namespace

std::string formatCheckTable(const CheckResult& r) {
  std::string out = fmt::format("{} [{}, {}] on {} ({} {}, {})\n  variant {}\n", r.label, r.lang, r.precision,
                                r.device.name, r.device.backend, r.device.driver, r.device.driverInfo, r.key);
  out += fmt::format("  {:<18} {:>9} {:>9} {:>6} {:>6} {:>8} {:>8} {:>9} {:>10} {:>10} {:>9}\n", "category",
                     "vectors", "pass", "warn", "fail", "dev-nan", "model-nan", "unbounded", "max-rel",
                     "mean-rel", "max-ulp");
  for (const auto& t : r.categories) out += row(t);
  if (r.categories.size() > 1) out += row(r.total);
  out += fmt::format("  wall {:.2f} s, device {:.3f} s: {}\n", r.wallSeconds, r.deviceSeconds,
                     r.passed() ? (r.total.warn ? "PASS (with warnings)" : "PASS") : "FAIL");
  if (r.total.modelNonFinite) {
    std::string where;
    for (const auto& t : r.categories)
      if (t.modelNonFinite) where += fmt::format("{}{} {}", where.empty() ? "" : ", ", t.category, t.modelNonFinite);
    out += fmt::format("  finding: the model itself is non-finite on {} vectors ({}): not a device failure\n",
                       r.total.modelNonFinite, where);
  }
  return out;
}

std::string formatFailures(const CheckResult& r) {
  std::string out;
  if (r.failures.empty()) return out;
  const ref::Format format = r.precision == "fp16" ? ref::Format::fp16 : ref::Format::fp32;
  out += fmt::format("  first {} failing vectors (inputs as the device saw them{}; the unrounded ones are row INDEX of "
                     "`brdfgen vectors --category CATEGORY`):\n",
                     r.failures.size(), format == ref::Format::fp16 ? ", rounded to fp16" : "");
  for (const auto& f : r.failures) {
    const auto& j = f.judgement;
    out += fmt::format("  FAIL {}[{}]\n", f.category, f.index);
    out += fmt::format("       n = {}  v = {}  l = {}\n", vec(f.input.n), vec(f.input.v), vec(f.input.l));
    out += fmt::format("       albedo = {}  f0 = {}  roughness = {:a}  metalness = {:a}\n", vec(f.input.albedo),
                       vec(f.input.f0), f.input.roughness, f.input.metalness);
    for (int c = 0; c < 3; ++c) {
      const double d = j.device[c];
      std::string verdict;
      if (std::isnan(d)) {
        verdict = j.admitsNan[c] ? "ok (NaN allowed)" : "<< NaN not allowed";
      } else if (d < j.lo[c]) {
        verdict = fmt::format("<< {:.3g} ulp below", (j.lo[c] - d) / ref::quantum(j.lo[c], format));
      } else if (d > j.hi[c]) {
        verdict = fmt::format("<< {:.3g} ulp above", (d - j.hi[c]) / ref::quantum(j.hi[c], format));
      } else {
        verdict = "ok";
      }
      out += fmt::format("       {}: device {:<16a} allowed [{:a}, {:a}]  {}\n", "rgb"[c], d, j.lo[c], j.hi[c], verdict);
      out += fmt::format("          = {:<16.9g}         [{:.9g}, {:.9g}]  model {:.9g}\n", d, j.lo[c], j.hi[c],
                         j.reference[c]);
    }
  }
  return out;
}

nlohmann::json toJson(const CheckResult& r) {
  auto tally = [](const CategoryTally& t) {
    return nlohmann::json{{"category", t.category},         {"vectors", t.vectors},
                          {"pass", t.pass},                 {"warn", t.warn},
                          {"fail", t.fail},                 {"device_non_finite", t.deviceNonFinite},
                          {"model_non_finite", t.modelNonFinite}, {"unbounded", t.unbounded},
                          {"max_rel_error", t.maxRelError}, {"mean_rel_error", t.meanRelError()},
                          {"max_ulp_error", t.maxUlpError}};
  };
  nlohmann::json cats = nlohmann::json::array();
  for (const auto& t : r.categories) cats.push_back(tally(t));
  return {{"label", r.label},
          {"variant", r.key},
          {"lang", r.lang},
          {"precision", r.precision},
          {"device", {{"backend", r.device.backend}, {"name", r.device.name}, {"driver", r.device.driver},
                      {"driver_info", r.device.driverInfo}}},
          {"categories", cats},
          {"total", tally(r.total)},
          {"passed", r.passed()},
          {"wall_seconds", r.wallSeconds},
          {"device_seconds", r.deviceSeconds}};
}

std::string formatCrossTable(const std::string& title, const CrossResult& cross,
                             const std::vector<std::string>& pathNames, const std::vector<std::string>& skipped) {
  std::string out = title + "\n";
  for (size_t p = 0; p < cross.paths.size(); ++p)
    out += fmt::format("  path {}: {:<28} on {} ({} {})\n", p + 1, pathNames[p], cross.paths[p].device.name,
                       cross.paths[p].device.backend, cross.paths[p].device.driverInfo);
  for (const auto& s : skipped) out += "  skipped: " + s + "\n";
  out += fmt::format("  {:<18}", "category");
  for (size_t p = 0; p < cross.paths.size(); ++p) out += fmt::format(" | {:^27}", fmt::format("path {}", p + 1));
  out += " | max disagreement\n";
  out += fmt::format("  {:<18}", "");
  for (size_t p = 0; p < cross.paths.size(); ++p) out += fmt::format(" | {:>6} {:>5} {:>5} {:>8}", "pass", "warn", "fail", "dev-nan");
  out += " | between paths (ulp)\n";
  for (size_t c = 0; c < cross.maxDisagreementUlps.size(); ++c) {
    const auto& [category, ulps] = cross.maxDisagreementUlps[c];
    out += fmt::format("  {:<18}", category);
    for (const auto& path : cross.paths) {
      const CategoryTally& t = category == "all" ? path.total : path.categories[c];
      out += fmt::format(" | {:>6} {:>5} {:>5} {:>8}", t.pass, t.warn, t.fail, t.deviceNonFinite);
    }
    out += fmt::format(" | {:.1f}\n", ulps);
  }
  bool passed = true;
  for (const auto& path : cross.paths) passed = passed && path.passed();
  out += std::string("  ") + (passed ? "PASS on every path" : "FAIL on some path") + "\n";
  return out;
}

}  // namespace brdfgen::conformance
