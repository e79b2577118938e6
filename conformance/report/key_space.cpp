#include "conformance/report/key_space.h"

#include <fmt/format.h>

#include <algorithm>

#include "conformance/report/check_report.h"

namespace brdfgen::conformance {

std::string targetName(const Target& t) { return fmt::format("{} {}", name(t.lang), name(t.precision)); }

KeySpaceProjection projectKeySpace(const SweepResult& r, size_t warmBefore, const PipelineCost& cost, size_t validKeys,
                                   size_t targets) {
  KeySpaceProjection p;
  p.warmShare = r.checks ? double(warmBefore) / double(r.checks) : 0;
  const double perCheck = r.checks ? r.seconds / double(r.checks) : 0;
  // A warm check costs `ratio` of a cold one (the sample's ratio: a ratio, not a difference,
  // so that the machine's load, which scales both, cancels); the run's mean is the mix of
  // its warm and cold checks.
  p.ratio = cost.cold > 0 ? std::clamp(cost.warm / cost.cold, 0.0, 1.0) : 1.0;
  p.coldPerCheck = perCheck / (p.warmShare * p.ratio + 1 - p.warmShare);
  p.warmPerCheck = p.coldPerCheck * p.ratio;
  p.allChecks = double(validKeys) * double(targets);
  p.state = warmBefore == 0          ? "cold"
            : warmBefore == r.checks ? "warm"
                                     : fmt::format("mixed ({:.0f} % warm)", 100 * p.warmShare);
  return p;
}

nlohmann::json keySpaceJson(const SweepRequest& req, const SweepResult& r, const KeySpaceProjection& p,
                            const PipelineCost& cost, size_t warmBefore, size_t validKeys,
                            const std::string& cacheDir) {
  nlohmann::json failures = nlohmann::json::array();
  for (const auto& f : r.failures) {
    nlohmann::json j = f.error.empty() ? toJson(f.result) : nlohmann::json::object();
    j.update({{"key", f.key.str()}, {"lang", name(f.target.lang)}, {"precision", name(f.target.precision)}});
    if (!f.error.empty()) j["error"] = f.error;
    failures.push_back(j);
  }
  nlohmann::json results = nlohmann::json::array();
  for (size_t i = 0; i < r.results.size(); ++i) {
    const auto& c = r.results[i];
    nlohmann::json j = {{"key", req.keys[i / req.targets.size()].str()},
                        {"target", targetName(req.targets[i % req.targets.size()])},
                        {"status", name(c.status)}};
    if (c.status == SweepCheck::Status::error) {
      j["error"] = c.error;
    } else {
      j.update({{"vectors", c.vectors}, {"pass", c.pass}, {"warn", c.warn}, {"fail", c.fail}});
    }
    results.push_back(j);
  }
  return {{"keys", req.keys.size()},
          {"targets", req.targets.size()},
          {"checks", r.checks},
          {"passed", r.passed},
          {"failed", r.failed},
          {"errors", r.errors},
          {"vectors", r.vectors},
          {"seconds", r.seconds},
          {"threads", r.threads},
          {"checks_per_minute", r.checksPerMinute()},
          {"valid_keys", validKeys},
          {"pipelines",
           {{"state", p.state},
            {"warm_checks", warmBefore},
            {"sample", cost.sample},
            {"cold_cpu_seconds_per_check", cost.cold},
            {"warm_cpu_seconds_per_check", cost.warm},
            {"warm_over_cold", p.ratio},
            {"cache", cacheDir}}},
          {"projection", {{"cold_seconds", p.coldSeconds()}, {"warm_seconds", p.warmSeconds()}}},
          {"failures", failures},
          {"results", results}};
}

}  // namespace brdfgen::conformance
