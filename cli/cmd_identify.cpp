// `brdfgen identify --include FILE --lang L --precision P [-I DIR]`: which variant the
// include computes (conformance/check/identify.h, docs/identify.md).
#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/file_options.h"
#include "cli/options.h"
#include "conformance/backends/select.h"
#include "conformance/check/identify.h"
#include "gen/compiler.h"
#include "gen/io.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen::cli {
namespace {

struct IdentifyOptions {
  IncludeOptions include;
  std::string lang = "glsl", precision = "fp32", device, json, inputs = "auto";
  uint64_t count = 4000, seed = 1;
};

int runIdentify(const IdentifyOptions& o) {
  if (!o.include.given()) throw UserError("identify needs --include FILE (the include to identify)");
  if (!o.json.empty()) requireOutputFile(o.json);
  VariantUnderTest sel;
  sel.key = presetKey("lecture");  // the kernel does not depend on the key
  sel.label = "identify";
  sel.lang = parseLanguage(o.lang);
  sel.precision = parsePrecision(o.precision);
  conformance::IdentifyRequest req;
  req.includeText = o.include.load(sel).text;
  req.origin = o.include.origin();
  req.lang = sel.lang;
  req.precision = sel.precision;
  req.selection.randomCount = o.count;
  req.selection.seed = o.seed;
  req.inputs = o.inputs == "given"      ? conformance::F0Inputs::given
               : o.inputs == "workflow" ? conformance::F0Inputs::workflow
                                        : conformance::F0Inputs::automatic;
  const CompilerWarmUp warmUp({sel.lang});  // glslang's tables built while the device opens
  auto backend = backends::openBackend("vulkan", o.device);
  if (sel.precision == Precision::fp16 && !backend->device().shaderFloat16)
    throw UserError(backend->device().name + " has no shaderFloat16: identify an fp16 include on another device");
  const auto r = conformance::identify(req, *backend);
  fmt::print("{}", conformance::formatIdentify(r));
  if (!o.json.empty()) {
    nlohmann::json ranking = nlohmann::json::array();
    for (const auto& s : r.ranked) {
      nlohmann::json fails = nlohmann::json::object();
      for (const auto& [c, n] : s.failsPerCategory) fails[c] = n;
      ranking.push_back({{"key", s.key.str()},
                         {"vectors", s.vectors},
                         {"pass", s.admitted - s.warn},
                         {"warn", s.warn},
                         {"fail", s.fail},
                         {"unbounded", s.unbounded},
                         {"fails_per_category", fails}});
    }
    const nlohmann::json j = {{"include", o.include.file},
                              {"lang", o.lang},
                              {"precision", o.precision},
                              {"device", r.device.name},
                              {"vectors", r.vectors},
                              {"keys_examined", r.keysExamined},
                              {"search_seconds", r.searchSeconds},
                              {"nearest_preset", r.nearestPreset},
                              {"differs_from_preset", r.differsFromPreset},
                              {"matched", r.matched()},
                              {"inputs", r.workflowInputs ? "workflow" : "given"},
                              {"inputs_chosen_automatically", !r.inputsNote.empty()},
                              {"residue", r.residue},
                              {"ranking", ranking}};
    writeFileAtomically(o.json, j.dump(2) + "\n");
  }
  return r.matched() ? 0 : 1;
}

}  // namespace

void addIdentify(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("identify",
                                 "which variant an include computes: one device run, a key-space search on the CPU");
  auto o = std::make_shared<IdentifyOptions>();
  o->include.add(*cmd, "the include to identify (defining brdf_direct)");
  cmd->add_option("--lang", o->lang, "glsl (default) or hlsl");
  cmd->add_option("--precision", o->precision, "fp32 (default) or fp16");
  cmd->add_option("--device", o->device, "device name substring or index (see `brdfgen devices`)");
  cmd->add_option("--vectors", o->count, "random vectors besides the stiff categories (default: 4000)")
      ->check(wholeNumber(1, 10000000));
  cmd->add_option("--seed", o->seed, "seed of the random vectors (default: 1)")->check(wholeNumber(0, kAnyUint64));
  fileOption(cmd->add_option("--json", o->json, "also write the ranking as JSON to FILE"), FileRole::outputFile);
  cmd->add_option("--inputs", o->inputs,
                  "where f0 comes from: auto (default: workflow when the include's outputs do not depend on f0, "
                  "measured on the device), given (f0 is an input), workflow (f0 = mix(0.04, albedo, metalness))")
      ->check(CLI::IsMember({"auto", "given", "workflow"}));
  cmd->footer(
      "Exit status: 0 a key admits every in-contract vector; 1 no key does (the best is printed with its fail "
      "share); 2 bad input or error.");
  cmd->callback([&run, o] { run = [o] { return runIdentify(*o); }; });
}

}  // namespace brdfgen::cli
