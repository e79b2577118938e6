// Vectors of one category in batches, straight into the caller's buffer: the batch form of
// Category::make, and what VectorStream fills its chunks with.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>

#include "conformance/vectors/vectors.h"

namespace brdfgen::vectors {

// out[k] = categories()[category].make(seed, first + k) for every k, bit for bit: random and
// workflow a block at a time (random_batch.h), the fixed categories one by one (a few hundred
// vectors in all).
void fill(size_t category, uint64_t seed, uint64_t first, std::span<BrdfInput> out);

}  // namespace brdfgen::vectors
