// Combinatorial coverage of the variant key space: a small set of valid keys in
// which every pair of axis values that validity allows appears at least once, so a bug
// that needs two values together (a template that does not compile beside another, a
// slot one value computes and another reads) shows up without compiling every key.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "model/variant_key.h"

namespace brdfgen {

// A pair (a=x, b=y) of different axes is "allowed" when some valid key contains both.
// The valid keys are enumerated once (an odometer over axisValues() filtered by
// invalidReason(), as allValidKeys() does), and held as one bit set per value; the set is
// built greedily, AETG-style, choosing values only among valid keys (ANDs of those sets), so
// every key it returns is valid. Parameterized values carry their default parameter.

struct PairwiseSet {
  std::vector<VariantKey> keys;  // valid, deterministic order
  size_t allowedPairs = 0;       // value pairs across axes that some valid key contains
  size_t validKeys = 0;          // size of the key space they were drawn from
};

// Deterministic: the same table gives the same keys in the same order.
PairwiseSet pairwiseKeys();

// For every axis value that appears in some valid key, one valid key that has it: `base`
// with that one axis changed when that is valid, else the valid key with that value that
// differs from `base` in the fewest axes (the first such in allValidKeys() order). `base`
// (which must be valid) comes first; no key appears twice.
std::vector<VariantKey> valueCoveringKeys(const VariantKey& base);

// Every preset's key, then valueCoveringKeys(first preset's key), without repeats: each
// shipped variant and each axis value at least once (`brdfgen compile --all-values`).
std::vector<VariantKey> presetAndValueKeys();

// The algorithm on its own, over value indices, for any table (tests run it on spaces larger
// than terms.def's): `rows` are the distinct allowed tuples, row[c] < sizes[c] for each column
// c < sizes.size() <= kAxisCount.
using ValueCode = std::array<uint8_t, kAxisCount>;
struct PairCover {
  std::vector<size_t> rows;  // indices into the rows given, covering every allowed pair
  size_t allowedPairs = 0;   // pairs of values (in different columns) that some row contains
};
PairCover coverPairs(const std::vector<ValueCode>& rows, const std::vector<size_t>& sizes);

}  // namespace brdfgen
