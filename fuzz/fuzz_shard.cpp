// A shard's results as merge checks them (cli/shard.h): any JSON in, a digest and either ""
// or one reason out, never a crash or an exception other than the JSON parser's.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "cli/shard.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    return 0;  // not JSON: merge refuses it before these checks
  }
  // merge checks these only on an object with a results array (readShard).
  if (!doc.is_object() || !doc.contains("results") || !doc["results"].is_array()) return 0;
  const std::string digest = brdfgen::cli::resultsDigest(doc["results"]);
  if (digest.size() != 16) __builtin_trap();
  const std::string why = brdfgen::cli::resultsInconsistency(doc);
  if (!why.empty() && why.find('\n') != std::string::npos) __builtin_trap();  // one line
  // merge recomputes the digest of what it parsed from what the run dumped: it must survive the
  // round trip (numbers included).
  if (brdfgen::cli::resultsDigest(nlohmann::json::parse(doc["results"].dump())) != digest) __builtin_trap();
  return 0;
}
