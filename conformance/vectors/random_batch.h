// The random and workflow categories a block of vectors at a time (random_batch.cpp): what
// VectorStream fills the caller's buffer with, the same vectors as makeRandom and makeWorkflow.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>

#include "conformance/vectors/vectors.h"

namespace brdfgen::vectors {

// makeWorkflow's seed: makeRandom's vectors on a stream of their own ("workflow" in ASCII)
constexpr uint64_t kWorkflowSeed = 0x776F726B666C6F77ull;

// How far (absolutely) a direction component's double may lie from the one makeRandom computes
// for fillRandom's float to be makeRandom's: 100 times the bound derived at fillBlock's guard
// (random_batch.cpp). A vector with a component nearer a float rounding boundary than this is made
// by makeRandom itself.
constexpr double kRandomGuard = 0x1p-40;

// The compilations of the block: the widest the CPU runs, or one named (tests compare each).
enum class BlockCode { widest, avx512, avx2, baseline };
bool cpuRuns(BlockCode code);

// out[k] = makeRandom(seed, first + k) bit for bit; returns how many makeRandom made (the guard's).
size_t fillRandom(uint64_t seed, uint64_t first, std::span<BrdfInput> out, double guard = kRandomGuard,
                  BlockCode code = BlockCode::widest);
// out[k] = makeWorkflow(seed, first + k) bit for bit.
void fillWorkflow(uint64_t seed, uint64_t first, std::span<BrdfInput> out);

// sin and cos of x[j] in [0, 2 pi), within 2^-52 of the exact values (not libm's bits).
void sinCosTurn(const double* x, double* s, double* c, size_t count);

}  // namespace brdfgen::vectors
