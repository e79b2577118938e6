// The brdfgen subcommands. Each registers its options on the app and returns a runner.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace brdfgen::cli {

using Runner = std::function<int()>;

// Every command, with its footer: the whole CLI definition (main parses with it; the file
// options test walks it).
void defineCommands(CLI::App& app, Runner& run);

void addEmit(CLI::App& app, Runner& run);
void addList(CLI::App& app, Runner& run);
void addCheck(CLI::App& app, Runner& run);
void addDevices(CLI::App& app, Runner& run);
void addVectors(CLI::App& app, Runner& run);
void addCompare(CLI::App& app, Runner& run);
void addCompile(CLI::App& app, Runner& run);
void addGolden(CLI::App& app, Runner& run);
void addProperties(CLI::App& app, Runner& run);
void addRender(CLI::App& app, Runner& run);
void addIdentify(CLI::App& app, Runner& run);
void addMerge(CLI::App& app, Runner& run);
void addRecommend(CLI::App& app, Runner& run);

}  // namespace brdfgen::cli
