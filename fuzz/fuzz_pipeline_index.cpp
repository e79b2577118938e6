// The pipeline cache's index as `check --pipeline-cache DIR` reads it (cli/pipeline_index.h): any
// text in, entries or a reason out, never a crash; what it accepts, written back, reads as the
// same entries.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "cli/pipeline_index.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // The header a run expects: the seeds carry it, so the fuzzer reaches the entries.
  const std::string header = std::string(brdfgen::cli::kIndexMagic) + "\tfuzz";
  std::string why;
  const auto entries = brdfgen::cli::parseIndex(text, header, why);
  if (!entries) {
    if (why.empty() || why.find('\n') != std::string::npos) __builtin_trap();  // a reason, one line
    return 0;
  }
  std::string again;
  const auto back = brdfgen::cli::parseIndex(brdfgen::cli::formatIndex(header, *entries), header, again);
  if (!back || *back != *entries) __builtin_trap();
  return 0;
}
