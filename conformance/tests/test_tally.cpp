// check's tallies: the resolution histogram's bins, computed from the binary exponent and the
// quarter-octave edges, against the library's log2 that decided them before (the frozen form
// below), on every edge's neighbours and on a million values across the range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "conformance/check/check.h"

namespace brdfgen::conformance {
namespace {

// The bin as ResolutionHistogram::add computed it through std::log2 (frozen).
int libraryBin(double x) {
  using H = ResolutionHistogram;
  if (!(x < INFINITY)) return H::kBins - 1;
  if (x <= std::ldexp(1.0, H::kMinExp)) return 0;
  const int b = 1 + static_cast<int>(std::floor((std::log2(x) - H::kMinExp) * H::kBinsPerOctave));
  return std::clamp(b, 1, H::kBins - 2);
}

TEST(ResolutionHistogram, BinsAsTheLibraryLog2DecidesThemAtEveryEdge) {
  int checked = 0;
  for (int e = ResolutionHistogram::kMinExp - 4; e <= 14; ++e)
    for (int q = 0; q < 4; ++q) {
      const double edge = std::ldexp(std::exp2(q / 4.0), e);
      double below = edge, above = edge;
      for (int step = 0; step < 200; ++step) {
        ASSERT_EQ(ResolutionHistogram::binOf(below), libraryBin(below)) << below;
        ASSERT_EQ(ResolutionHistogram::binOf(above), libraryBin(above)) << above;
        below = std::nextafter(below, 0.0);
        above = std::nextafter(above, INFINITY);
        checked += 2;
      }
      // and a little farther out, where the exponent decides alone
      for (double rel : {1e-12, 1e-9, 1e-6, 1e-3}) {
        EXPECT_EQ(ResolutionHistogram::binOf(edge * (1 - rel)), libraryBin(edge * (1 - rel)));
        EXPECT_EQ(ResolutionHistogram::binOf(edge * (1 + rel)), libraryBin(edge * (1 + rel)));
      }
    }
  EXPECT_EQ(checked, (14 - ResolutionHistogram::kMinExp + 5) * 4 * 400);
}

TEST(ResolutionHistogram, BinsAsTheLibraryLog2DecidesThemAcrossTheRange) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> log2x(-50.0, 20.0);
  for (int i = 0; i < 1000000; ++i) {
    const double x = std::exp2(log2x(rng));
    ASSERT_EQ(ResolutionHistogram::binOf(x), libraryBin(x)) << x;
  }
  for (double x : {0.0, 1e-300, 5e-324, 0x1p-40, std::nextafter(0x1p-40, 1.0), 1.0, 1e300, double(INFINITY)})
    EXPECT_EQ(ResolutionHistogram::binOf(x), libraryBin(x)) << x;
}

// A mutant that drops the fallback next to the edges must fail the edge test: the library's
// rounded log2 puts some values one bin off the exact one there.
TEST(ResolutionHistogram, TheLibraryDisagreesWithTheExactBinNextToSomeEdge) {
  int differ = 0;
  for (int e = -30; e <= 0; ++e) {
    const double edge = std::ldexp(1.0, e);
    double below = edge;
    for (int step = 0; step < 8; ++step) {
      below = std::nextafter(below, 0.0);
      const int exact = 1 + (e - 1 - ResolutionHistogram::kMinExp) * ResolutionHistogram::kBinsPerOctave + 3;
      differ += libraryBin(below) != std::clamp(exact, 1, ResolutionHistogram::kBins - 2);
    }
  }
  EXPECT_GT(differ, 0) << "the fallback next to the edges would be untested";
}

}  // namespace
}  // namespace brdfgen::conformance
