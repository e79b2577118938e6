// The templates embedded into the binary (gen/embed_templates.cmake, gen/template_store.h) are
// exactly the source tree's templates/**.tmpl in their forms (model/template_forms.cmake): the
// same names, plus XEps for each X with a floorable denominator, and the same bytes where no form
// is derived. An installed brdfgen reads nothing else, so this is what makes its output the tree's.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "conformance/tests/cli_runner.h"
#include "gen/template_store.h"

namespace brdfgen {
namespace {

namespace fs = std::filesystem;

TEST(EmbeddedTemplates, EqualTheSourceTree) {
  const fs::path root = fs::path(BRDFGEN_SOURCE_DIR) / "templates";
  std::set<std::string> expected;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file() || e.path().extension() != ".tmpl") continue;
    const std::string name = e.path().lexically_relative(root).generic_string();
    expected.insert(name);
    std::string_view embedded;
    ASSERT_NO_THROW(embedded = templateText(name)) << name << " is in templates/ but not embedded: rebuild";
    const std::string text = testing::slurp(e.path().string());
    if (text.find("floorable(") != std::string::npos)
      expected.insert(name.substr(0, name.size() - 5) + "Eps.tmpl");
    else if (text.find("{{") == std::string::npos || name.find('/') == std::string::npos)
      EXPECT_EQ(std::string(embedded), text) << name << " differs from its embedded copy";
  }
  std::set<std::string> names;
  for (std::string_view n : templateNames()) names.insert(std::string(n));
  EXPECT_EQ(names, expected);
  EXPECT_GE(expected.size(), 30u);
}

}  // namespace
}  // namespace brdfgen
