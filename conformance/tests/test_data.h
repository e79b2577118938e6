// The test data under conformance/tests/data/ (engines' clean-room includes, fp16 spellings,
// glslang crash cases): one reader for every test that opens them.
#pragma once
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace brdfgen::testing {

inline std::string dataPath(const std::string& name) {
  return std::string(BRDFGEN_SOURCE_DIR) + "/conformance/tests/data/" + name;
}

// The file's bytes; a missing file is a test failure naming it (and an empty text).
inline std::string dataFile(const std::string& name) {
  std::ifstream in(dataPath(name), std::ios::binary);
  EXPECT_TRUE(in.good()) << name;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace brdfgen::testing
