#include "conformance/vectors/vectors.h"

#include <algorithm>

#include <fmt/format.h>

#include "conformance/vectors/batch.h"
#include "conformance/vectors/random_batch.h"
#include "conformance/vectors/sampling.h"
#include "model/error.h"

namespace brdfgen::vectors {

const std::vector<Category>& categories() {
  static const std::vector<Category> list = {
      {"random",
       "n over the sphere; v, l stratified over its hemisphere; r, m, albedo, f0 in [0,1], with exact endpoints "
       "(m = 0 and m = 1 1/8 each; r, albedo in {0, 1} and f0 in {0.04, albedo} 1/16 each)",
       0, makeRandom},
      {"workflow",
       "as random, with f0 = mix(0.04, albedo, metalness): the metallic workflow's F0, for includes that derive "
       "F0 from the base colour (see check --inputs workflow)",
       4096, makeWorkflow},
      {"roughness-zero",
       "r in {0, 1e-4, 0.045, 0.0469, 0.089} x n.h in {1, 1-2^-11, 1-2^-24} (l fitted to hit n.h): D's peak, "
       "where the a2 clamp is all that keeps 1/(pi a2) finite",
       roughnessZeroCount(), makeRoughnessZero},
      {"alpha2-underflow",
       "r^4 below fp16's smallest normal 2^-14 (r <= 0.088) near the peak: a2 = r^4 is subnormal or 0 in fp16, "
       "and only the 1e-7 clamp (itself subnormal in fp16) is left",
       alpha2UnderflowCount(), makeAlpha2Underflow},
      {"cancellation",
       "n.h within a few ULPs of 1 in fp32 and fp16, r 0.02..0.7: n.h^2 (a2 - 1) + 1 cancels to a few "
       "surviving digits, which D then squares",
       cancellationCount(), makeCancellation},
      {"grazing",
       "n.v and/or n.l in {0, 1e-7, 1e-4, 1e-2} (exact, axis frames), and both 0 together: the G terms' "
       "limits and the lecture's 4 max(n.v, n.l) = 0, i.e. 0/0",
       grazingCount(), makeGrazing},
      {"backfacing",
       "n.v < 0 or n.l < 0 (or both) as normal maps produce: the saturates and the raw dots of the denominator",
       backfacingCount(), makeBackfacing},
      {"unnormalized",
       "|v|, |l| or |n| = 1 + 2^-23 .. 2^-10 (v, l along n): outside the contract (unit vectors), so judged "
       "for robustness only unless --strict-domain",
       unnormalizedCount(), makeUnnormalized},
      {"opposite",
       "l = -v exactly (v + l = 0, h = normalize(0)) and l within 2^-23..0.1 rad of -v: the half vector's "
       "0/0 and its near-singular normalize",
       oppositeCount(), makeOpposite},
      {"mirror",
       "l = reflect(-v, n): h = n, so n.h = 1 and v.h = n.v; n.v 0.01..1, r 0..1, axis and sphere frames: "
       "D at its peak for every roughness",
       mirrorCount(), makeMirror},
      {"retro", "l = v: h = v, v.h = 1, so pow(1 - v.h, 5) = pow(0, 5) and F = f0; n.v 0..1, r 0..1", retroCount(),
       makeRetro},
      {"fresnel-edges",
       "f0 in {0, 1, (0, 0.5, 1)} with v.h in {1e-7 .. 0.1} (v, l nearly opposite) and v.h at or rounding "
       "above 1 (|v| = |l| slightly > 1, l one float step from v): Schlick's ends",
       fresnelEdgesCount(), makeFresnelEdges},
      {"subnormal",
       "fp32 subnormals (2^-149 .. 2^-127) in roughness, metalness, albedo, f0, direction components and dots: "
       "flush-to-zero on either side; in fp16 runs they round to 0 on the host",
       subnormalCount(), makeSubnormal},
      {"huge",
       "HDR albedo and f0 of 1e4 .. FLT_MAX (the entry point has no light intensity, so albedo and f0 may "
       "exceed 1 here): overflow to inf; in fp16 runs >= 65520 rounds to inf on the host",
       hugeCount(), makeHuge},
  };
  return list;
}

size_t categoryIndex(std::string_view name) {
  const auto& list = categories();
  for (size_t i = 0; i < list.size(); ++i)
    if (list[i].name == name) return i;
  std::string names;
  for (const auto& c : list) names += (names.empty() ? "" : ", ") + std::string(c.name);
  throw UserError("unknown vector category '" + std::string(name) + "'; categories are: " + names);
}

const Category& findCategory(std::string_view name) { return categories()[categoryIndex(name)]; }

Selection defaultSelection() {
  Selection s;
  for (size_t i = 0; i < categories().size(); ++i) s.categories.push_back(i);
  return s;
}

VectorStream::VectorStream(Selection selection) : sel_(std::move(selection)) {
  for (size_t c : sel_.categories) {
    const Category& cat = categories()[c];
    total_ += cat.fixedCount ? cat.fixedCount : sel_.randomCount;
  }
}

size_t VectorStream::next(std::span<BrdfInput> out, std::span<uint8_t> categoryOfEach) {
  size_t n = 0;
  while (n < out.size() && cat_ < sel_.categories.size()) {
    const size_t c = sel_.categories[cat_];
    const Category& cat = categories()[c];
    const uint64_t count = cat.fixedCount ? cat.fixedCount : sel_.randomCount;
    if (index_ >= count) {
      ++cat_;
      index_ = 0;
      continue;
    }
    const size_t take = static_cast<size_t>(std::min<uint64_t>(out.size() - n, count - index_));
    fill(c, sel_.seed, index_, out.subspan(n, take));
    std::fill_n(categoryOfEach.begin() + n, take, static_cast<uint8_t>(c));
    index_ += take;
    n += take;
  }
  return n;
}

void fill(size_t category, uint64_t seed, uint64_t first, std::span<BrdfInput> out) {
  static const size_t random = categoryIndex("random"), workflow = categoryIndex("workflow");
  if (category == random) {
    fillRandom(seed, first, out);
  } else if (category == workflow) {
    fillWorkflow(seed, first, out);
  } else {
    const auto make = categories()[category].make;
    for (size_t k = 0; k < out.size(); ++k) out[k] = make(seed, first + k);
  }
}

uint64_t hash64(uint64_t seed, uint64_t index, uint64_t stream) {
  // splitmix64 finalizer over a combination of the three words
  uint64_t z = seed * 0x9E3779B97F4A7C15ull ^ (index + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull ^
               (stream + 1) * 0x94D049BB133111EBull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double uniform01(uint64_t seed, uint64_t index, uint64_t stream) {
  return static_cast<double>(hash64(seed, index, stream) >> 11) * 0x1p-53;
}

std::string toCsvHeader() {
  return "category,index,nx,ny,nz,vx,vy,vz,lx,ly,lz,albedo_r,albedo_g,albedo_b,roughness,metalness,"
         "f0_r,f0_g,f0_b\n";
}

std::string toCsvRow(std::string_view category, uint64_t index, const BrdfInput& in) {
  const float* f = &in.n[0];
  std::string row = fmt::format("{},{}", category, index);
  for (uint32_t k = 0; k < kInputFloats; ++k) row += fmt::format(",{:a}", f[k]);
  return row + "\n";
}

}  // namespace brdfgen::vectors
