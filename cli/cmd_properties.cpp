// `brdfgen properties`: the physical properties of presets or variants, measured on a device
// from the emitted include (conformance/properties/properties.h). Claimed properties must
// hold (exit 1 otherwise); unclaimed ones are printed as measurements.
#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/file_options.h"
#include "cli/options.h"
#include "conformance/backends/select.h"
#include "conformance/properties/properties.h"
#include "conformance/report/junit.h"
#include "gen/compiler.h"
#include "gen/io.h"
#include "model/error.h"

namespace brdfgen::cli {

namespace {

struct PropertiesOptions {
  VariantOptions variants;
  std::string backend = "vulkan", device, json, junit;
  IncludeOptions include;
  bool allowSkip = false;
  uint64_t vectors = 20000, seed = 1;
};

std::string verdictOf(const conformance::PropertyRow& r) {
  if (!r.conclusive()) return r.claim.claimed ? "inconclusive" : "not claimed (inconclusive)";
  if (r.claim.claimed) return r.holds() ? "holds" : "FAILS";
  return r.holds() ? "not claimed (holds here)" : "not claimed (does not hold)";
}

std::string resultOf(const conformance::PropertyRow& r) {
  if (r.isIntegral) {
    const auto& c = r.integral;
    std::string s =
        fmt::format("{:.7g} {} {:.7g}: off by {:.2g}, tolerance {:.2g} = quad {:.1g} + input {:.1g} + impl {:.1g}",
                    c.device, c.upperBound ? "vs bound" : "vs", c.expected, c.deviation(), c.tolerance(), c.quadrature,
                    c.inputRounding, c.implementation);
    if (c.deviceNonFinite) s += fmt::format("; {} non-finite", c.deviceNonFinite);
    if (!c.conclusive()) s += "; the precision allows any value at some node";
    if (c.outsideInterval) s += fmt::format("; {} nodes outside their interval", c.outsideInterval);
    return s;
  }
  const auto& c = r.count;
  std::string s;
  if (std::string_view(r.property) == "reciprocity")
    s = fmt::format("{} violations; worst {:.2g} of the allowance; model asymmetry {:.1g} (limit {:.0e})", c.violations,
                    c.worst, c.modelAsymmetry, conformance::kModelReciprocity);
  else
    s = fmt::format("{} negative ({} more within precision){}", c.violations, c.admitted,
                    c.modelHolds ? "" : "; the model itself is negative");
  if (c.deviceNonFinite) s += fmt::format("; {} non-finite (counted by check)", c.deviceNonFinite);
  if (c.unstable) s += fmt::format("; stability: {} NaN/inf where the model is finite", c.unstable);
  return s;
}

nlohmann::json toJson(const conformance::PropertyRow& r) {
  nlohmann::json j = {{"property", r.property},
                      {"claimed", r.claim.claimed},
                      {"why", r.claim.why},
                      {"holds", r.holds()},
                      {"conclusive", r.conclusive()}};
  if (r.isIntegral) {
    const auto& c = r.integral;
    j.update({{"at", c.at},
              {"expected", c.expected},
              {"upper_bound", c.upperBound},
              {"device", c.device},
              {"model", c.model},
              {"tolerance", c.tolerance()},
              {"quadrature", c.quadrature},
              {"input_rounding", c.inputRounding},
              {"implementation", c.implementation},
              {"samples", c.samples},
              {"outside_interval", c.outsideInterval},
              {"device_non_finite", c.deviceNonFinite}});
  } else {
    const auto& c = r.count;
    j.update({{"at", c.at},
              {"samples", c.samples},
              {"violations", c.violations},
              {"admitted", c.admitted},
              {"worst", c.worst},
              {"model_asymmetry", c.modelAsymmetry},
              {"model_holds", c.modelHolds},
              {"device_non_finite", c.deviceNonFinite},
              {"unstable", c.unstable}});
  }
  return j;
}

int runProperties(const PropertiesOptions& o) {
  if (o.backend != "vulkan" && o.backend != "opengl")
    throw UserError("properties run on a device: use --backend vulkan or opengl, not '" + o.backend + "'");
  if (!o.json.empty()) requireOutputFile(o.json);  // before any work
  const auto selections = o.variants.expand();
  std::string include;
  if (!o.include.given() && !o.include.dirs.empty())
    throw UserError("-I DIR goes with --include FILE: it is where FILE's own #include files are");
  if (o.include.given()) {
    if (selections.size() != 1)
      throw UserError("--include measures one include: give one --preset or --variant, one --lang and one --precision");
    include = o.include.load(selections.front()).text;
  }
  const CompilerWarmUp warmUp(languagesOf(selections));  // glslang's tables built while the device opens
  auto backend = backends::openBackend(o.backend, o.device);
  const auto api = conformance::apiOf(o.backend);
  conformance::PropertyPoints points;
  points.vectors = o.vectors;
  points.seed = o.seed;
  bool allHold = true;
  nlohmann::json report = nlohmann::json::array();
  conformance::junit::Report junit("properties");
  std::vector<std::string> skipped;
  size_t ran = 0;
  for (const auto& s : selections) {
    const std::string title = fmt::format("{} [{}, {}]", s.label, name(s.lang), name(s.precision));
    if (const std::string why = whyCannotRun(o.backend, *backend, s.lang, s.precision); !why.empty()) {
      fmt::print("{}: skipped: {}\n\n", title, why);
      junit.addSkippedProperties(s, o.backend, why);
      skipped.push_back(title + " on " + o.backend + ": " + why);
      continue;
    }
    ++ran;
    conformance::PropertyTarget target;
    target.key = s.key;
    target.label = s.label;
    target.lang = s.lang;
    target.precision = s.precision;
    target.api = api;
    target.includeText = include;
    if (!include.empty()) target.includeOrigin = o.include.origin();
    target.hasProbe = include.empty();
    conformance::PropertyRun run(target, *backend);
    const auto rows = conformance::measureProperties(run, points);
    junit.addProperties(s, o.backend, backend->device().name, rows);
    fmt::print("{} on {}\n  variant {}\n", title, backend->device().name, s.key.str());
    std::vector<std::string> notes;
    for (const auto& r : rows) {
      const std::string at = r.isIntegral ? r.integral.at : r.count.at;
      fmt::print("  {:<19} {:<26} {:<27} {}\n", r.property, at, verdictOf(r), resultOf(r));
      const std::string note = fmt::format("{}: {}", r.property, r.claim.why);
      if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
      allHold = allHold && !r.failsClaim();
      nlohmann::json j = toJson(r);
      j.update({{"label", s.label}, {"key", s.key.str()}, {"lang", name(s.lang)}, {"precision", name(s.precision)}});
      report.push_back(j);
    }
    if (!target.hasProbe)
      fmt::print(
          "  D normalization, weak white furnace: not measured: they need D and G1 alone, from the term "
          "probe of an emitted include\n");
    fmt::print("  why claimed or not:\n");
    for (const auto& n : notes) fmt::print("    {}\n", n);
    fmt::print("\n");
  }
  if (ran == 0) return nothingRan(skipped, o.allowSkip);
  if (!o.json.empty()) writeFileAtomically(o.json, report.dump(2) + "\n");
  if (!o.junit.empty()) junit.write(o.junit);
  return allHold ? 0 : 1;
}

}  // namespace

void addProperties(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand(
      "properties", "measure physical properties (reciprocity, D normalization, furnaces, E <= 1) on a device");
  auto o = std::make_shared<PropertiesOptions>();
  o->variants.add(*cmd, /*multiple=*/true);
  cmd->add_option("--backend", o->backend, "vulkan (default) or opengl");
  cmd->add_option("--device", o->device, "device name substring or index (see `brdfgen devices`)");
  cmd->add_option("--vectors", o->vectors,
                  "random vectors (and pairs) for non-negativity and reciprocity (default: 20000)")
      ->check(wholeNumber(1, 1000000000));
  cmd->add_option("--seed", o->seed, "seed of the random vectors (default: 1)")->check(wholeNumber(0, kAnyUint64));
  addTimeout(*cmd);
  fileOption(cmd->add_option("--json", o->json, "also write the measurements as JSON to FILE"), FileRole::outputFile);
  fileOption(
      cmd->add_option("--junit", o->junit,
                      "also write JUnit XML to FILE: a testsuite per preset/variant x target, a testcase per property "
                      "(unclaimed ones skipped, as measurements)"),
      FileRole::outputFile);
  o->include.add(*cmd,
                 "measure your own include (defining brdf_direct) against --preset/--variant's claims and reference");
  cmd->add_flag("--allow-skip", o->allowSkip,
                "exit 0 when every requested run was skipped (default: exit 3, nothing ran)");
  cmd->footer(kExitCodesHelp);
  cmd->callback([&run, o] { run = [o] { return runProperties(*o); }; });
}

}  // namespace brdfgen::cli
