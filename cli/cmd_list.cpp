#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "conformance/judge/claims.h"
#include "model/presets.h"
#include "model/variant_key.h"

namespace brdfgen::cli {

namespace {
// The physical properties a key claims (conformance/judge/claims.h), by name.
std::vector<std::pair<std::string, const conformance::Claim*>> claimList(const conformance::Claims& c) {
  return {{"non-negative", &c.nonNegative},
          {"reciprocal", &c.reciprocal},
          {"normalized-d", &c.normalizedD},
          {"weak-furnace", &c.weakFurnace},
          {"energy-bounded", &c.energyBounded}};
}
}  // namespace

void addList(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("list", "presets, axes with their values, and the number of valid keys");
  auto json = std::make_shared<bool>(false);
  auto keys = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "machine-readable, with valid_count (and keys with --keys)");
  cmd->add_flag("--keys", *keys, "enumerate every valid key");
  cmd->callback([&run, json, keys] {
    run = [json, keys] {
      if (*json) {
        nlohmann::ordered_json j;
        for (const auto& p : presets()) {
          const auto claims = conformance::claimsOf(presetKey(p.name));
          nlohmann::ordered_json c;
          for (const auto& [name, claim] : claimList(claims))
            c[name] = {{"claimed", claim->claimed}, {"why", claim->why}};
          j["presets"].push_back(
              {{"name", p.name}, {"key", p.key}, {"description", p.description}, {"source", p.source}, {"claims", c}});
        }
        for (const auto& a : axes())
          j["axes"].push_back({{"name", a.name}, {"title", a.title}, {"values", axisValues(a.axis)}});
        j["valid_count"] = countValidKeys();
        if (*keys) forEachValidKey([&](const VariantKey& k) { j["keys"].push_back(k.str()); });
        fmt::print("{}\n", j.dump(2));
        return 0;
      }
      if (*keys) {
        forEachValidKey([](const VariantKey& k) { fmt::print("{}\n", k.str()); });
        return 0;
      }
      fmt::print("presets:\n");
      for (const auto& p : presets()) {
        fmt::print("  {:<16} {}\n", p.name, p.description);
        std::string claimed, not_;
        // claimList points into its argument: keep the Claims alive for the loop.
        const auto claims = conformance::claimsOf(presetKey(p.name));
        for (const auto& [name, claim] : claimList(claims))
          (claim->claimed ? claimed : not_) += (claim->claimed ? claimed : not_).empty() ? name : " " + name;
        fmt::print("  {:<16} claims {}{}\n", "", claimed, not_.empty() ? "" : "; not " + not_);
      }
      fmt::print("axes:\n");
      for (const auto& a : axes()) {
        std::string values;
        for (const auto& v : axisValues(a.axis)) values += (values.empty() ? "" : " ") + v;
        fmt::print("  {:<8} {:<34} {}\n", a.name, a.title, values);
      }
      fmt::print("valid keys: {} (enumerate with --keys or --json --keys)\n", countValidKeys());
      fmt::print("claims: the physical properties `brdfgen properties` holds a key to (docs/properties.md)\n");
      return 0;
    };
  });
}

}  // namespace brdfgen::cli
