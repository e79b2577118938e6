// The README's promise: its second command is what CI runs.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <vector>

namespace {

std::vector<std::string> commandLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("bash .ci/setup", 0) == 0) out.push_back(line);
  return out;
}

TEST(Readme, StartsWithTwoCommandsAndCiRunsTheSecond) {
  const auto readme = commandLines(std::string(BRDFGEN_SOURCE_DIR) + "/README.md");
  const auto ci = commandLines(std::string(BRDFGEN_SOURCE_DIR) + "/.ci/run");
  ASSERT_GE(readme.size(), 2u);
  ASSERT_EQ(ci.size(), 1u);
  EXPECT_EQ(readme[1], ci[0]);
  EXPECT_NE(readme[0].find("brdfgen check"), std::string::npos);
  EXPECT_NE(readme[1].find("ctest"), std::string::npos);
}

}  // namespace
