#include <fmt/core.h>

#include <fstream>
#include <sstream>

#include "conformance/backends/select.h"
#include "conformance/check.h"
#include "conformance/check_report.h"
#include "gen/cli/commands.h"
#include "gen/cli/options.h"
#include "gen/cli/progress.h"
#include "gen/error.h"
#include "gen/io.h"

namespace brdfgen::cli {

namespace {
struct CheckOptions {
  VariantOptions variants;
  std::string backend = "vulkan", device, include, json;
  std::vector<std::string> categories;
  uint64_t count = 100000, seed = 1;
  size_t failures = 8;
};

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError("cannot read include " + path + ": no such file or not readable");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

void addCheck(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("check", "run presets or variants on a device against the CPU reference");
  auto o = std::make_shared<CheckOptions>();
  o->variants.add(*cmd, /*multiple=*/true);
  cmd->add_option("--backend", o->backend, "vulkan (default) or opengl");
  cmd->add_option("--device", o->device, "device name substring or index (see `brdfgen devices`)");
  cmd->add_option("--vectors", o->count, "random vectors per run (default: 100000)");
  cmd->add_option("--seed", o->seed, "seed of the random vectors (default: 1)");
  cmd->add_option("--category", o->categories, "vector categories to run, repeatable (default: all)");
  cmd->add_option("--include", o->include,
                  "check your own include (defining brdf_direct) against --preset/--variant's reference");
  cmd->add_option("--failures", o->failures, "failing vectors to print (default: 8)");
  cmd->add_option("--json", o->json, "also write the results as JSON to FILE");
  cmd->callback([&run, o] {
    run = [o] {
      const auto selections = o->variants.expand();
      if (!o->include.empty() && selections.size() != 1)
        throw UserError("--include checks one include: give one --preset or --variant, one --lang and one "
                        "--precision");
      const std::string userInclude = o->include.empty() ? "" : readFile(o->include);
      vectors::Selection sel = vectors::defaultSelection();
      sel.randomCount = o->count;
      sel.seed = o->seed;
      if (!o->categories.empty()) {
        sel.categories.clear();
        for (const auto& c : o->categories) sel.categories.push_back(vectors::categoryIndex(c));
      }
      auto backend = backends::openBackend(o->backend, o->device);
      const auto api = o->backend == "opengl" ? conformance::Api::opengl : conformance::Api::vulkan;
      bool allPassed = true;
      nlohmann::json report = nlohmann::json::array();
      for (const auto& s : selections) {
        if (s.precision == Precision::fp16 && !backend->device().shaderFloat16) {
          fmt::print("{} [{}, fp16]: skipped: {} has no 16-bit arithmetic ({})\n\n", s.label(), name(s.lang),
                     backend->device().name, o->backend);
          continue;
        }
        if (api == conformance::Api::opengl && s.lang == Language::hlsl) {
          fmt::print("{} [hlsl, {}]: skipped: the opengl backend takes GLSL only\n\n", s.label(),
                     name(s.precision));
          continue;
        }
        conformance::CheckRequest req;
        req.key = s.key;
        req.label = s.label();
        req.lang = s.lang;
        req.precision = s.precision;
        req.api = api;
        req.includeText = userInclude;
        req.selection = sel;
        req.keepFailures = o->failures;
        Progress bar(fmt::format("{} [{}, {}]", s.label(), name(s.lang), name(s.precision)));
        const auto result = conformance::runCheck(req, *backend, [&](uint64_t d, uint64_t t) { bar.update(d, t); });
        bar.finish();
        fmt::print("{}", conformance::formatCheckTable(result));
        if (!result.passed()) fmt::print("{}", conformance::formatFailures(result));
        fmt::print("\n");
        allPassed = allPassed && result.passed();
        report.push_back(conformance::toJson(result));
      }
      if (!o->json.empty()) writeFileAtomically(o->json, report.dump(2) + "\n");
      return allPassed ? 0 : 1;
    };
  });
}

}  // namespace brdfgen::cli
