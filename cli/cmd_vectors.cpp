#include <fmt/core.h>

#include "cli/commands.h"
#include "cli/file_options.h"
#include "cli/options.h"
#include "conformance/vectors/vectors.h"
#include "gen/io.h"

namespace brdfgen::cli {

void addVectors(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("vectors", "dump test vectors of a category as CSV (hex-float, exact)");
  auto category = std::make_shared<std::string>("random");
  auto count = std::make_shared<uint64_t>(16);
  auto seed = std::make_shared<uint64_t>(1);
  auto out = std::make_shared<std::string>();
  auto listOnly = std::make_shared<bool>(false);
  cmd->add_option("--category", *category, "category name (default: random)");
  cmd->add_option("--count", *count, "vectors of an unbounded (random) category (default: 16)")
      ->check(wholeNumber(0, 100000000));
  cmd->add_option("--seed", *seed, "seed (default: 1)")->check(wholeNumber(0, kAnyUint64));
  fileOption(cmd->add_option("-o,--output", *out, "write the CSV to FILE (default: stdout)"), FileRole::outputFile);
  cmd->add_flag("--list", *listOnly, "list the categories instead");
  cmd->callback([&run, category, count, seed, out, listOnly] {
    run = [category, count, seed, out, listOnly] {
      if (*listOnly) {
        for (const auto& c : vectors::categories())
          fmt::print("{:<18} {:>6}  {}\n", c.name, c.fixedCount ? std::to_string(c.fixedCount) : "random",
                     c.description);
        return 0;
      }
      if (!out->empty()) requireOutputFile(*out);
      const auto& cat = vectors::findCategory(*category);
      const uint64_t n = cat.fixedCount ? cat.fixedCount : *count;
      std::string csv = vectors::toCsvHeader();
      for (uint64_t i = 0; i < n; ++i) csv += vectors::toCsvRow(cat.name, i, cat.make(*seed, i));
      if (out->empty())
        fmt::print("{}", csv);
      else
        writeFileAtomically(*out, csv);
      return 0;
    };
  });
}

}  // namespace brdfgen::cli
