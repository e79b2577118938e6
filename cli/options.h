// Options every subcommand that takes variants shares: --preset, --variant, --lang,
// --precision. Unknown names are UserErrors listing what is accepted.
#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/kernel/kernel.h"
#include "conformance/variant_under_test.h"
#include "gen/include_file.h"
#include "model/syntax.h"
#include "model/variant_key.h"

namespace brdfgen::cli {

// A preset (labelled by its name) or a --variant key (labelled "variant") in a language and
// precision: conformance/variant_under_test.h's type, the one every stage tests.
using conformance::VariantUnderTest;
VariantUnderTest variantUnderTest(const VariantKey& key, const std::string& label, Language lang, Precision precision);
// The selections' languages, in their order (repeats kept: CompilerWarmUp drops them).
std::vector<Language> languagesOf(const std::vector<VariantUnderTest>& selections);

struct VariantOptions {
  std::vector<std::string> presetNames, variants, langs, precisions;
  // multiple: --preset/--lang/--precision may repeat, and "all" is accepted; the
  // defaults are then every preset, both languages, both precisions.
  void add(CLI::App& cmd, bool multiple);
  VariantUnderTest single() const;               // exactly one (emit)
  std::vector<VariantUnderTest> expand() const;  // the cross product (check)

  // The --lang / --precision lists (multiple form: "all" or nothing gives both).
  std::vector<Language> languageList() const;
  std::vector<Precision> precisionList() const;
};

// --full (every valid key) or --limit N: the first N valid keys, or with a seed N drawn
// uniformly without replacement, in key order. `what` describes the choice for a header.
std::vector<VariantKey> keySpace(bool full, size_t limit, std::optional<uint64_t> seed, std::string& what);

// "12.3 s", "4.5 min", "2.1 h".
std::string formatDuration(double seconds);

// Why `backend` (its name, as --backend takes it) cannot run this language and precision
// on its device, or "" when it can.
std::string whyCannotRun(const std::string& backend, const backends::Backend& b, Language lang, Precision precision);

// --include FILE and -I DIR (check, properties, identify, render): the user's include, read
// and compiled up front, in a child first (cli/compile_first.h) (gen/include_file.h, conformance/kernel/kernel.h), so bad input is exit 2 before any
// device work, even when every run would be skipped.
struct IncludeOptions {
  std::string file;
  std::vector<std::string> dirs;
  // nested: also -I DIR (commands whose kernels resolve the include's own #include files)
  void add(CLI::App& cmd, const std::string& help, bool nested = true);
  bool given() const { return !file.empty(); }
  // Reads FILE, prints its notes on stderr, and compiles it for `sel`'s target.
  UserInclude load(const VariantUnderTest& sel) const;
  conformance::IncludeOrigin origin() const { return {file, dirs}; }
};

// Runs that could not run: exit 3 with one line on stderr naming them, or 0 with
// --allow-skip. `ran` runs executed; `skipped` "what: why" for each skipped one.
int nothingRan(const std::vector<std::string>& skipped, bool allowSkip);

// The exit status paragraph of --help.
extern const char* const kExitCodesHelp;

// A whole number in [lo, hi], checked on the option's text before conversion: "-1" and
// values past 2^64 are refused with the range, never wrapped to a huge unsigned number.
CLI::Validator wholeNumber(uint64_t lo, uint64_t hi);
constexpr uint64_t kAnyUint64 = ~uint64_t(0);
// A finite real number in [lo, hi] (or (lo, hi] when `openLow`), checked on the option's text:
// nan, inf and out-of-range values are refused with the range (exit 2), never used.
CLI::Validator realNumber(double lo, double hi, bool openLow = false);

// --timeout S (device watchdog, conformance/backends/backend.h) on a command that runs a device.
void addTimeout(CLI::App& cmd);

// Wraps the include in the check kernel and compiles + validates it (no device needed).
std::vector<uint32_t> compileInclude(const std::string& includeText, const VariantUnderTest& sel);

}  // namespace brdfgen::cli
