#include "conformance/vectors/vectors.h"

#include <fmt/format.h>

#include "conformance/vectors/sampling.h"
#include "gen/error.h"

namespace brdfgen::vectors {

const std::vector<Category>& categories() {
  static const std::vector<Category> list = {
      {"random", "n over the sphere; v, l stratified over its hemisphere; r, m, albedo, f0 in [0,1]",
       0, makeRandom},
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
    out[n] = cat.make(sel_.seed, index_++);
    categoryOfEach[n] = static_cast<uint8_t>(c);
    ++n;
  }
  return n;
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
