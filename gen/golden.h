// Golden files: the include of every preset x language x precision, committed under
// golden/ as <preset>.<lang>.<precision>.<ext> (ext: glsl or hlsl), exactly the bytes
// `brdfgen emit --preset P --lang L --precision X` writes. A template or emitter change then
// shows up in review as a diff of these files. `brdfgen golden --check|--update DIR` and
// conformance/tests/test_golden.cpp use what is here; see docs/golden.md.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/syntax.h"

namespace brdfgen {

struct GoldenFile {
  std::string name;  // "lecture.glsl.fp32.glsl"
  std::string presetName;
  Language lang;
  Precision precision;
};

// Every preset x {glsl, hlsl} x {fp32, fp16}, in presets() order.
std::vector<GoldenFile> goldenFiles();

std::string goldenFileName(std::string_view preset, Language lang, Precision precision);

// Whether a file name follows the naming scheme <preset>.<lang>.<precision>.<lang>, with
// the preset a non-empty run of [A-Za-z0-9_-]; its preset part when it does. Only such
// files are ever compared, reported as stale or removed.
std::optional<std::string> goldenPresetOf(std::string_view fileName);

// The file's contents, emitted in-process (no compile check: callers decide).
std::string goldenText(const GoldenFile& file);

// The first line (1-based) where two texts differ, with both versions of it ("<end of file>"
// past the last line).
struct FirstDifference {
  size_t line = 0;
  std::string expected, actual;
};
std::optional<FirstDifference> firstDifference(std::string_view expected, std::string_view actual);

// A unified-diff-like excerpt of the first changed region (from the first differing line to
// where the texts agree again for 3 lines): "--- expectedName", "+++ actualName",
// "@@ -a,n +a,m @@", up to 3 lines of context around it, at most maxLines '-' and maxLines
// '+' lines, and a note when more differences follow. "" when the texts are equal.
std::string diffExcerpt(std::string_view expected, std::string_view actual, std::string_view expectedName,
                        std::string_view actualName, size_t maxLines = 12);

}  // namespace brdfgen
