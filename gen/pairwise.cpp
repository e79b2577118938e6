#include "gen/pairwise.h"

#include <algorithm>
#include <bit>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "model/presets.h"

namespace brdfgen {
namespace {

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

// The rows as one bit set per value (bit r of value g's set: row r has g), 64 rows a word. The
// rows holding a partial tuple are the AND of its values' sets, kept as their nonzero words: a
// greedy step finds its seed pair's rows in one pass of rows / 64 words, not of every row, and
// each column it fixes keeps only the words it still meets.
class RowSets {
 public:
  struct Word {
    uint32_t index;  // rows 64 index .. 64 index + 63
    uint64_t bits;
  };
  RowSets(const std::vector<ValueCode>& rows, size_t columns, const std::vector<size_t>& offset)
      : words_((rows.size() + 63) / 64), bits_(offset[columns] * words_, 0), span_(offset[columns], {words_, 0}) {
    for (size_t c = 0; c < columns; ++c) {
      uint64_t* column = &bits_[offset[c] * words_];
      for (size_t r = 0; r < rows.size(); ++r) column[rows[r][c] * words_ + r / 64] |= uint64_t(1) << (r % 64);
    }
    for (size_t g = 0; g < span_.size(); ++g)
      for (size_t w = 0; w < words_; ++w)
        if (set(g)[w]) span_[g] = {std::min(span_[g].first, w), w + 1};
  }
  // Whether some row holds both g and h.
  bool meet(size_t g, size_t h) const {
    const uint64_t *a = set(g), *b = set(h);
    for (size_t w = std::max(span_[g].first, span_[h].first); w < std::min(span_[g].second, span_[h].second); ++w)
      if (a[w] & b[w]) return true;
    return false;
  }
  // The rows holding both g and h.
  void both(size_t g, size_t h, std::vector<Word>& out) const {
    out.clear();
    const uint64_t *a = set(g), *b = set(h);
    for (size_t w = std::max(span_[g].first, span_[h].first); w < std::min(span_[g].second, span_[h].second); ++w)
      if (const uint64_t m = a[w] & b[w]) out.push_back({static_cast<uint32_t>(w), m});
  }
  // Whether some row of `rows` holds g.
  bool meets(size_t g, const std::vector<Word>& rows) const {
    const uint64_t* a = set(g);
    for (const Word& x : rows)
      if (x.bits & a[x.index]) return true;
    return false;
  }
  // `rows` less the rows that do not hold g.
  void keep(size_t g, std::vector<Word>& rows) const {
    const uint64_t* a = set(g);
    size_t kept = 0;
    for (const Word& x : rows)
      if (const uint64_t m = x.bits & a[x.index]) rows[kept++] = {x.index, m};
    rows.resize(kept);
  }
  // The lowest row of a nonempty set.
  static size_t first(const std::vector<Word>& rows) {
    return size_t(rows.front().index) * 64 + static_cast<size_t>(std::countr_zero(rows.front().bits));
  }

 private:
  const uint64_t* set(size_t g) const { return &bits_[g * words_]; }
  size_t words_;
  std::vector<uint64_t> bits_;
  std::vector<std::pair<size_t, size_t>> span_;  // per value: the words its rows lie in, [first, last)
};

// The valid keys as value indices, found once.
struct KeySpace {
  std::vector<size_t> sizes;                              // values per axis, in axes() order
  std::array<std::vector<AxisValue>, kAxisCount> values;  // with their default parameter
  std::vector<ValueCode> valid;                           // allValidKeys() order

  VariantKey key(const ValueCode& code) const {
    VariantKey k;
    for (size_t c = 0; c < kAxisCount; ++c) k[axes()[c].axis] = values[c][code[c]];
    return k;
  }
};

// A value as VariantKey::parse spells it out, default parameter included: parse a key that
// has it (other axes at their first value; parse does not check validity).
AxisValue parsedValue(size_t axis, size_t value) {
  std::string text;
  for (size_t c = 0; c < kAxisCount; ++c) {
    const auto& list = axisValues(axes()[c].axis);
    text += (text.empty() ? "" : ",") + std::string(axes()[c].name) + "=" + list[c == axis ? value : 0];
  }
  try {
    return VariantKey::parse(text)[axes()[axis].axis];
  } catch (const std::exception&) {
    // A value that needs a parameter and has no default (allValidKeys leaves it unset too).
    return {axisValues(axes()[axis].axis)[value], std::nullopt};
  }
}

KeySpace enumerateKeySpace() {
  KeySpace space;
  for (size_t c = 0; c < kAxisCount; ++c) {
    const auto& list = axisValues(axes()[c].axis);
    if (list.size() > 255) throw std::logic_error("pairwise: more than 255 values on one axis");
    space.sizes.push_back(list.size());
    for (size_t v = 0; v < list.size(); ++v) space.values[c].push_back(parsedValue(c, v));
  }
  if (std::find(space.sizes.begin(), space.sizes.end(), 0u) != space.sizes.end()) return space;
  forEachValidCode([&](const ValueIndices& code) { space.valid.push_back(code); });
  return space;
}

void appendUnique(std::vector<VariantKey>& keys, const VariantKey& k) {
  if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
}

}  // namespace

PairCover coverPairs(const std::vector<ValueCode>& rows, const std::vector<size_t>& sizes) {
  const size_t columns = sizes.size();
  std::vector<size_t> offset(columns + 1, 0);
  for (size_t c = 0; c < columns; ++c) offset[c + 1] = offset[c] + sizes[c];
  const size_t values = offset[columns];
  auto id = [&](size_t c, size_t v) { return offset[c] + v; };

  std::vector<size_t> columnOf(values);
  for (size_t c = 0; c < columns; ++c)
    for (size_t v = 0; v < sizes[c]; ++v) columnOf[id(c, v)] = c;

  // Every allowed pair (some row holds both values: their sets meet) starts uncovered;
  // pending[g] counts the uncovered pairs of value g.
  const RowSets sets(rows, columns, offset);
  PairCover result;
  PairFlags uncovered(values);
  std::vector<size_t> pending(values, 0);
  for (size_t g = 0; g < values; ++g)
    for (size_t h = g + 1; h < values; ++h)
      if (columnOf[g] != columnOf[h] && sets.meet(g, h)) {
        uncovered.at(g, h) = 1;
        ++pending[g];
        ++pending[h];
        ++result.allowedPairs;
      }
  size_t remaining = result.allowedPairs;

  SplitMix64 rng{0x62726466'67656e33ull};  // "brdfgen3"
  std::vector<RowSets::Word> seedRows, candidate;
  std::vector<size_t> order, fixed;
  std::vector<uint8_t> present;
  while (remaining > 0) {
    // Seed pair, as AETG: the value with the most uncovered pairs, and among its uncovered
    // partners the one with the most uncovered pairs itself (ties: lowest id).
    const size_t g = static_cast<size_t>(std::max_element(pending.begin(), pending.end()) - pending.begin());
    size_t h = values;
    for (size_t k = 0; k < values; ++k)
      if (columnOf[k] != columnOf[g] && uncovered.at(g, k) && (h == values || pending[k] > pending[h])) h = k;
    sets.both(g, h, seedRows);

    size_t bestRow = RowSets::first(seedRows), bestGain = 0;
    for (int cand = 0; cand < kCandidates; ++cand) {
      order.clear();
      for (size_t c = 0; c < columns; ++c)
        if (c != columnOf[g] && c != columnOf[h]) order.push_back(c);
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
        for (size_t v = 0; v < sizes[c]; ++v) present[v] = sets.meets(id(c, v), candidate);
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
        sets.keep(id(c, best), candidate);
      }
      if (gain > bestGain) {
        bestGain = gain;
        bestRow = RowSets::first(candidate);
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

PairwiseSet pairwiseKeys() {
  // Built once per process: the table it depends on is compiled in (over its 4 417 728 valid
  // keys, enumerating them takes most of the second of CPU it costs: docs/performance.md).
  static const PairwiseSet set = [] {
    const KeySpace space = enumerateKeySpace();
    const PairCover cover = coverPairs(space.valid, space.sizes);
    PairwiseSet out;
    out.allowedPairs = cover.allowedPairs;
    out.validKeys = space.valid.size();
    for (size_t r : cover.rows) out.keys.push_back(space.key(space.valid[r]));
    return out;
  }();
  return set;
}

std::vector<VariantKey> valueCoveringKeys(const VariantKey& base) {
  const KeySpace space = enumerateKeySpace();
  // base as value indices (a value not in the table cannot occur: parse rejects it).
  ValueCode baseCode{};
  for (size_t c = 0; c < kAxisCount; ++c) {
    const auto& list = axisValues(axes()[c].axis);
    baseCode[c] = static_cast<uint8_t>(std::find(list.begin(), list.end(), base[axes()[c].axis].value) - list.begin());
  }
  std::vector<VariantKey> out{base};
  for (size_t c = 0; c < kAxisCount; ++c) {
    for (size_t v = 0; v < space.sizes[c]; ++v) {
      VariantKey k = base;
      k[axes()[c].axis] = space.values[c][v];
      if (!invalidReason(k)) {
        appendUnique(out, k);
        continue;
      }
      const ValueCode* nearest = nullptr;
      int nearestDistance = 0;
      for (const ValueCode& code : space.valid) {
        if (code[c] != v) continue;
        int d = 0;
        for (size_t i = 0; i < kAxisCount; ++i) d += code[i] != baseCode[i];
        if (!nearest || d < nearestDistance) {
          nearest = &code;
          nearestDistance = d;
        }
      }
      if (nearest) appendUnique(out, space.key(*nearest));  // none: the value is in no valid key
    }
  }
  return out;
}

std::vector<VariantKey> presetAndValueKeys() {
  std::vector<VariantKey> out;
  for (const Preset& p : presets()) appendUnique(out, presetKey(p.name));
  if (!presets().empty())
    for (const VariantKey& k : valueCoveringKeys(presetKey(presets().front().name))) appendUnique(out, k);
  return out;
}

}  // namespace brdfgen
