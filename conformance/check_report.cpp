#include "conformance/check_report.h"

#include <fmt/format.h>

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
  if (r.total.modelNonFinite)
    out += fmt::format("  finding: the model itself is non-finite on {} vectors (not a device failure)\n",
                       r.total.modelNonFinite);
  return out;
}

std::string formatFailures(const CheckResult& r) {
  std::string out;
  for (const auto& f : r.failures) {
    const auto& j = f.judgement;
    out += fmt::format("  FAIL {}[{}]: n={} v={} l={} albedo={} roughness={:a} metalness={:a} f0={}\n", f.category,
                       f.index, vec(f.input.n), vec(f.input.v), vec(f.input.l), vec(f.input.albedo),
                       f.input.roughness, f.input.metalness, vec(f.input.f0));
    for (int c = 0; c < 3; ++c)
      out += fmt::format("       [{}] device {:a} ({:.9g})  allowed [{:a}, {:a}]  model {:.17g}\n", "rgb"[c],
                         j.device[c], j.device[c], j.lo[c], j.hi[c], j.reference[c]);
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

}  // namespace brdfgen::conformance
