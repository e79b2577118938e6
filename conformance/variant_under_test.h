// What a check, a property run, a picture, a sweep, the compile matrix and JUnit test: a
// variant key in a language and precision, computed by an include (the generator's, or a
// user's own file). One type for all of them; each stage adds how it tests it.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "model/syntax.h"
#include "model/variant_key.h"

namespace brdfgen::conformance {

// A language and precision: what a key is emitted and compiled as ("glsl fp32").
struct Target {
  Language lang = Language::glsl;
  Precision precision = Precision::fp32;
};

// Where a user's include came from (check --include FILE -I DIR): errors name `path` and
// its lines, and its own #include "x" resolve inside `dirs` only (gen/include_file.h).
struct IncludeOrigin {
  std::string path;
  std::vector<std::string> dirs;
};

struct VariantUnderTest {
  VariantKey key;
  std::string label;  // the preset's name, or "variant"
  Language lang = Language::glsl;
  Precision precision = Precision::fp32;
  std::string includeText;                     // empty: emitted from the key
  std::optional<IncludeOrigin> includeOrigin;  // the user's include's file and -I directories
  Target target() const { return {lang, precision}; }
};

}  // namespace brdfgen::conformance
