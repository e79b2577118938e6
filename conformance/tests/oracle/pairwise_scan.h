// gen/pairwise.cpp's coverPairs as it was before the cover was built on bit sets (main at
// fad77b4): for every seed pair it scans every row. Copied unchanged but for its name and
// namespace (brdfgen::oracle) and `inline`; the oracle of test_pairwise.cpp (the cover must be
// this one's, key for key and in order) and the "before" of brdfgen_bench's pairwise/cover.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "gen/pairwise.h"

namespace brdfgen::oracle {
namespace pairwise_scan {

// splitmix64: the same sequence on every platform and standard library (std::
// distributions are not), so the covering set is the same everywhere.
struct SplitMix64 {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  size_t below(size_t n) { return static_cast<size_t>(next() % n); }
};

// Candidate keys built per greedy step (the first in column order, the others in shuffled
// column orders); the one covering the most new pairs is kept.
constexpr int kCandidates = 8;

// Pairs of values as flags in a V x V table (V = values over all columns), lower id first.
class PairFlags {
 public:
  explicit PairFlags(size_t values) : v_(values), flags_(values * values, 0) {}
  uint8_t& at(size_t g, size_t h) { return g < h ? flags_[g * v_ + h] : flags_[h * v_ + g]; }
  uint8_t at(size_t g, size_t h) const { return g < h ? flags_[g * v_ + h] : flags_[h * v_ + g]; }

 private:
  size_t v_;
  std::vector<uint8_t> flags_;
};

}  // namespace pairwise_scan

inline PairCover coverPairsByScan(const std::vector<ValueCode>& rows, const std::vector<size_t>& sizes) {
  const size_t columns = sizes.size();
  std::vector<size_t> offset(columns + 1, 0);
  for (size_t c = 0; c < columns; ++c) offset[c + 1] = offset[c] + sizes[c];
  const size_t values = offset[columns];
  auto id = [&](size_t c, size_t v) { return offset[c] + v; };

  // Every allowed pair starts uncovered; pending[g] counts the uncovered pairs of value g.
  PairCover result;
  pairwise_scan::PairFlags uncovered(values);
  std::vector<size_t> pending(values, 0);
  for (const ValueCode& row : rows)
    for (size_t i = 0; i < columns; ++i)
      for (size_t j = i + 1; j < columns; ++j) {
        uint8_t& f = uncovered.at(id(i, row[i]), id(j, row[j]));
        if (f) continue;
        f = 1;
        ++pending[id(i, row[i])];
        ++pending[id(j, row[j])];
        ++result.allowedPairs;
      }
  size_t remaining = result.allowedPairs;

  std::vector<size_t> columnOf(values);
  for (size_t c = 0; c < columns; ++c)
    for (size_t v = 0; v < sizes[c]; ++v) columnOf[id(c, v)] = c;

  pairwise_scan::SplitMix64 rng{0x62726466'67656e33ull};  // "brdfgen3"
  std::vector<uint32_t> seedRows, candidate;
  std::vector<size_t> order, fixed;
  std::vector<uint8_t> present;
  while (remaining > 0) {
    // Seed pair, as AETG: the value with the most uncovered pairs, and among its uncovered
    // partners the one with the most uncovered pairs itself (ties: lowest id).
    const size_t g = static_cast<size_t>(std::max_element(pending.begin(), pending.end()) - pending.begin());
    size_t h = values;
    for (size_t k = 0; k < values; ++k)
      if (columnOf[k] != columnOf[g] && uncovered.at(g, k) && (h == values || pending[k] > pending[h])) h = k;
    const size_t cg = columnOf[g], ch = columnOf[h];
    const size_t vg = g - offset[cg], vh = h - offset[ch];
    seedRows.clear();
    for (size_t r = 0; r < rows.size(); ++r)
      if (rows[r][cg] == vg && rows[r][ch] == vh) seedRows.push_back(static_cast<uint32_t>(r));

    size_t bestRow = seedRows.front(), bestGain = 0;
    for (int cand = 0; cand < pairwise_scan::kCandidates; ++cand) {
      order.clear();
      for (size_t c = 0; c < columns; ++c)
        if (c != cg && c != ch) order.push_back(c);
      if (cand > 0)
        for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
      // Fix one column at a time to the value, among the rows still possible, that covers the
      // most uncovered pairs with the columns fixed so far (ties: the value with the fewest
      // uncovered pairs overall, which has the fewest rows left to cover them in; then the
      // lowest index: on three binary columns this finds the optimum of four rows, where
      // preferring the most finds six). Rows stay valid by construction.
      candidate = seedRows;
      fixed = {g, h};
      size_t gain = 1;
      for (size_t c : order) {
        present.assign(sizes[c], 0);
        for (uint32_t r : candidate) present[rows[r][c]] = 1;
        size_t best = sizes[c], bestNew = 0;
        for (size_t v = 0; v < sizes[c]; ++v) {
          if (!present[v]) continue;
          size_t n = 0;
          for (size_t f : fixed) n += uncovered.at(f, id(c, v));
          if (best == sizes[c] || n > bestNew || (n == bestNew && pending[id(c, v)] < pending[id(c, best)])) {
            best = v;
            bestNew = n;
          }
        }
        gain += bestNew;
        fixed.push_back(id(c, best));
        std::erase_if(candidate, [&](uint32_t r) { return rows[r][c] != best; });
      }
      if (gain > bestGain) {
        bestGain = gain;
        bestRow = candidate.front();
      }
    }

    const ValueCode& row = rows[bestRow];
    for (size_t i = 0; i < columns; ++i)
      for (size_t j = i + 1; j < columns; ++j) {
        uint8_t& f = uncovered.at(id(i, row[i]), id(j, row[j]));
        if (!f) continue;
        f = 0;
        --pending[id(i, row[i])];
        --pending[id(j, row[j])];
        --remaining;
      }
    result.rows.push_back(bestRow);
  }
  return result;
}

}  // namespace brdfgen::oracle
