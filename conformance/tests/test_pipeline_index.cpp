// The pipeline cache's index text (cli/pipeline_index.h), text in and entries out: what
// `check --pipeline-cache` accepts, what it ignores with a reason, and that writing reads back.
#include <gtest/gtest.h>

#include "cli/pipeline_index.h"

namespace brdfgen::cli {
namespace {

const std::string kHeader = std::string(kIndexMagic) + "\t0.1.0\tllvmpipe";

TEST(PipelineIndex, ReadsWhatItWrites) {
  const IndexEntries entries = {{"glsl fp32", "ndf=ggx"}, {"hlsl fp16", "ndf=beckmann"}};
  std::string why;
  EXPECT_EQ(parseIndex(formatIndex(kHeader, entries), kHeader, why), entries);
  EXPECT_EQ(parseIndex(kHeader + "\n", kHeader, why), IndexEntries{});
  EXPECT_EQ(parseIndex(kHeader + "\nglsl fp32\tndf=ggx", kHeader, why), (IndexEntries{{"glsl fp32", "ndf=ggx"}}));
}

TEST(PipelineIndex, AnotherDevicesOrAMalformedIndexIsIgnoredWithItsReason) {
  std::string why;
  EXPECT_FALSE(parseIndex(std::string(kIndexMagic) + "\t0.0.9\tother\n", kHeader, why));
  EXPECT_EQ(why, "it was written by another brdfgen version or for another device");
  EXPECT_FALSE(parseIndex("", kHeader, why));
  EXPECT_EQ(why, "not a brdfgen pipeline index");
  for (const char* bad : {"\n\n", "\nno tab\n", "\na\tb\tc\n"}) {
    why.clear();
    EXPECT_FALSE(parseIndex(kHeader + bad, kHeader, why)) << bad;
    EXPECT_EQ(why, "a malformed line") << bad;
  }
}

}  // namespace
}  // namespace brdfgen::cli
