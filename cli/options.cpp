#include "cli/options.h"

#include <fmt/core.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <random>

#include "cli/compile_first.h"
#include "cli/file_options.h"
#include "conformance/backends/wgsl/node_worker.h"
#include "conformance/kernel/kernel.h"
#include "model/error.h"
#include "model/presets.h"

namespace brdfgen::cli {

void VariantOptions::add(CLI::App& cmd, bool multiple) {
  if (multiple) {
    cmd.add_option("--preset", presetNames, "preset name, repeatable, or 'all' (default: all)");
    cmd.add_option("--variant", variants, "variant key, repeatable (see `brdfgen list`)");
    cmd.add_option("--lang", langs, "glsl, hlsl or all (default: all)");
    cmd.add_option("--precision", precisions, "fp32, fp16 or all (default: all)");
  } else {
    cmd.add_option("--preset", presetNames, "preset name (see `brdfgen list`)")->expected(1);
    cmd.add_option("--variant", variants, "variant key (see `brdfgen list`)")->expected(1);
    cmd.add_option("--lang", langs, "glsl, hlsl or wgsl (default: glsl)")->expected(1);
    cmd.add_option("--precision", precisions, "fp32 or fp16 (default: fp32)")->expected(1);
  }
}

namespace {

std::vector<Language> languages(const std::vector<std::string>& names, bool multiple) {
  if (names.empty()) return multiple ? std::vector{Language::glsl, Language::hlsl} : std::vector{Language::glsl};
  std::vector<Language> out;
  for (const auto& n : names) {
    if (n == "all" && multiple) return {Language::glsl, Language::hlsl};
    out.push_back(parseLanguage(n));
  }
  return out;
}

std::vector<Precision> precisionsOf(const std::vector<std::string>& names, bool multiple) {
  if (names.empty()) return multiple ? std::vector{Precision::fp32, Precision::fp16} : std::vector{Precision::fp32};
  std::vector<Precision> out;
  for (const auto& n : names) {
    if (n == "all" && multiple) return {Precision::fp32, Precision::fp16};
    out.push_back(parsePrecision(n));
  }
  return out;
}

std::vector<std::pair<std::string, VariantKey>> keysOf(const VariantOptions& o, bool multiple) {
  std::vector<std::pair<std::string, VariantKey>> out;
  std::vector<std::string> names = o.presetNames;
  if (multiple && names.empty() && o.variants.empty()) names = {"all"};
  for (const auto& n : names) {
    if (n == "all" && multiple) {
      for (const auto& p : presets()) out.emplace_back(std::string(p.name), presetKey(p.name));
    } else {
      out.emplace_back(n, presetKey(n));
    }
  }
  for (const auto& v : o.variants) {
    VariantKey key = VariantKey::parse(v);
    requireValid(key);
    out.emplace_back("variant", key);
  }
  return out;
}

}  // namespace

VariantUnderTest variantUnderTest(const VariantKey& key, const std::string& label, Language lang, Precision precision) {
  VariantUnderTest v;
  v.key = key;
  v.label = label;
  v.lang = lang;
  v.precision = precision;
  return v;
}

VariantUnderTest VariantOptions::single() const {
  if (presetNames.empty() == variants.empty())
    throw UserError("give exactly one of --preset NAME or --variant KEY (see `brdfgen list`)");
  auto keys = keysOf(*this, false);
  return variantUnderTest(keys[0].second, keys[0].first, languages(langs, false)[0],
                          precisionsOf(precisions, false)[0]);
}

std::vector<VariantUnderTest> VariantOptions::expand() const {
  std::vector<VariantUnderTest> out;
  const auto ls = languages(langs, true);
  const auto ps = precisionsOf(precisions, true);
  for (const auto& [name, key] : keysOf(*this, true))
    for (Language l : ls)
      for (Precision p : ps) out.push_back(variantUnderTest(key, name, l, p));
  return out;
}

std::vector<Language> languagesOf(const std::vector<VariantUnderTest>& selections) {
  std::vector<Language> out;
  for (const auto& s : selections) out.push_back(s.lang);
  return out;
}

std::vector<Language> VariantOptions::languageList() const { return languages(langs, true); }
std::vector<Precision> VariantOptions::precisionList() const { return precisionsOf(precisions, true); }

std::vector<VariantKey> keySpace(bool full, size_t limit, std::optional<uint64_t> seed, std::string& what) {
  if (full) {
    what = "every valid key";
    return allValidKeys();
  }
  const size_t total = countValidKeys(), n = std::min(limit, total);
  std::vector<VariantKey> out;
  if (!seed) {
    for (size_t i = 0; i < n; ++i) out.push_back(validKeyAt(i));
    what = fmt::format("the first {} valid keys", n);
    return out;
  }
  // Selection sampling (Knuth's algorithm S) over the keys' indices; the engine's sequence is
  // fixed by the standard.
  std::mt19937_64 rng(*seed);
  for (size_t i = 0; i < total && out.size() < n; ++i)
    if (rng() % (total - i) < n - out.size()) out.push_back(validKeyAt(i));
  what = fmt::format("{} valid keys drawn with seed {}", n, *seed);
  return out;
}

std::string whyCannotRun(const std::string& backend, const backends::Backend& b, Language lang, Precision precision) {
  if (backend == "opengl" && !isGlsl(lang)) return "the opengl backend takes GLSL and GLSL ES only";
  if (!hasPrecision(lang, precision)) return "GLSL ES has no 16-bit arithmetic type (mediump is a hint)";
  if (backend == "opengl" && lang == Language::glsl_es && b.device().esContext.empty())
    return "OpenGL '" + b.device().name + "' gives no OpenGL ES 3.2 context through EGL, where GLSL ES runs";
  if ((backend == "dawn" || backend == "naga") && lang != Language::wgsl)
    return "the " + backend + " backend takes WGSL only";
  if (lang == Language::wgsl) {
    if (backend != "dawn" && backend != "naga" && backend != "vulkan")
      return "WGSL runs on --backend dawn (Tint) or naga (naga to SPIR-V, on the Vulkan device)";
    if (std::string why = backends::wgsl::NodeWorker::unavailableReason(); !why.empty()) return why;
  }
  if (backend == "dawn" && precision == Precision::fp16 && !b.device().shaderFloat16)
    return "the Dawn adapter " + b.device().name + " has no shader-f16: fp16 WGSL cannot run there";
  if (backend == "opengl" && precision == Precision::fp16)
    return "the opengl backend runs fp32 only: core GLSL has no 16-bit arithmetic";
  if (precision == Precision::fp16 && !b.device().shaderFloat16)
    return b.device().name + " has no 16-bit arithmetic (shaderFloat16)";
  return "";
}

CLI::Validator wholeNumber(uint64_t lo, uint64_t hi) {
  const std::string range = fmt::format("[{}, {}]", lo, hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        uint64_t v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        const bool digits =
            !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
        std::string shown = text.size() > 24 ? text.substr(0, 24) + "..." : text;
        if (!digits || ec != std::errc() || ptr != end || v < lo || v > hi)
          return fmt::format("{} is not a whole number in {}", shown, range);
        return "";
      },
      "UINT in " + range);
}

CLI::Validator realNumber(double lo, double hi, bool openLow) {
  const std::string range = fmt::format("{}{:g}, {:g}]", openLow ? "(" : "[", lo, hi);
  return CLI::Validator(
      [lo, hi, openLow, range](std::string& text) -> std::string {
        double v = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, v);
        const bool inside = openLow ? v > lo && v <= hi : v >= lo && v <= hi;  // false for NaN
        if (text.empty() || ec != std::errc() || ptr != end || !inside)
          return fmt::format("{} is not a number in {}", text.size() > 24 ? text.substr(0, 24) + "..." : text, range);
        return "";
      },
      "NUMBER in " + range);
}

void addTimeout(CLI::App& cmd) {
  cmd.add_option_function<double>(
         "--timeout", [](double s) { backends::setDeviceTimeout(s); },
         fmt::format("seconds each device wait may take before the run fails (default: {:g})",
                     backends::kDefaultDeviceTimeout))
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            double v = 0;
            const char* end = text.data() + text.size();
            const auto [ptr, ec] = std::from_chars(text.data(), end, v);
            if (ec != std::errc() || ptr != end || !(v > 0) || v > 86400)
              return (text.size() > 24 ? text.substr(0, 24) + "..." : text) +
                     " is not a number of seconds in (0, 86400]";
            return "";
          },
          "SECONDS in (0, 86400]"));
}

std::string formatDuration(double s) {
  if (s < 120) return fmt::format("{:.1f} s", s);
  if (s < 2 * 3600) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

void IncludeOptions::add(CLI::App& cmd, const std::string& help, bool nested) {
  fileOption(cmd.add_option("--include", file, help), FileRole::inputFile);
  if (!nested) return;
  fileOption(
      cmd.add_option("-I", dirs,
                     "directory for the #include \"x\" of your include, repeatable; nothing outside these directories "
                     "is read"),
      FileRole::inputDir)
      ->type_name("DIR");
}

UserInclude IncludeOptions::load(const VariantUnderTest& sel) const {
  UserInclude u = loadUserInclude(file, dirs);
  for (const auto& n : u.notes) fmt::print(stderr, "brdfgen: {}\n", n);
  const conformance::IncludeOrigin o = origin();
  auto compile = [&](const std::string& text) {
    conformance::buildCheckKernel(text, sel.lang, sel.precision, conformance::Api::vulkan,
                                  fmt::format("{} ({}, {})", sel.label, name(sel.lang), name(sel.precision)), &o);
  };
  // WGSL compiles in the Node worker, a process of its own already: no child needed.
  if (sel.lang != Language::wgsl) compileInChildFirst(file, u.text, compile);
  compile(u.text);
  return u;
}

int nothingRan(const std::vector<std::string>& skipped, bool allowSkip) {
  std::string list;
  for (const auto& s : skipped) list += (list.empty() ? "" : "; ") + s;
  std::fflush(stdout);
  if (allowSkip) {
    fmt::print(stderr, "brdfgen: note: nothing ran (--allow-skip): {}\n", list);
    return 0;
  }
  fmt::print(stderr, "brdfgen: nothing ran: every requested run was skipped: {} (exit 3; --allow-skip accepts this)\n",
             list);
  return 3;
}

const char* const kExitCodesHelp =
    "Exit status: 0 at least one run executed and every run passed; 1 a run failed (a vector outside its "
    "tolerance, a claimed property that does not hold); 2 bad input or error (one line on stderr, nothing "
    "written); 3 nothing ran: every requested run was skipped (--allow-skip makes that 0).";

std::vector<uint32_t> compileInclude(const std::string& includeText, const VariantUnderTest& sel) {
  return conformance::buildCheckKernel(includeText, sel.lang, sel.precision, conformance::Api::vulkan,
                                       sel.label + "." + std::string(name(sel.lang)))
      .spirv;
}

}  // namespace brdfgen::cli
