// The pipeline cache's index as text (cli/pipeline_cache.h keeps it in DIR/brdfgen-pipelines.txt):
// a header line naming the brdfgen version and the device, then one "TARGET<tab>KEY" line per
// pipeline the cache holds. Parsing and writing only, no file or device: fuzz/fuzz_pipeline_index.cpp
// fuzzes exactly what `check --pipeline-cache` reads.
#pragma once
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>

namespace brdfgen::cli {

using IndexEntries = std::set<std::pair<std::string, std::string>>;  // (target, key)

inline constexpr const char* kIndexMagic = "brdfgen-pipeline-index 1";

// The entries, or nullopt when the text is another device's or version's (its header differs),
// not an index, or malformed; `why` then says which, in a few words for a note.
std::optional<IndexEntries> parseIndex(std::string_view text, const std::string& header, std::string& why);
// The text parseIndex reads back as the same entries (targets and keys hold no tab or newline).
std::string formatIndex(const std::string& header, const IndexEntries& entries);

}  // namespace brdfgen::cli
