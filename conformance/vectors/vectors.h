// Test vectors: seeded, reproducible, tagged by category. A vector is a function of
// (category, seed, index), so any count streams in chunks without being stored.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace brdfgen::vectors {

// The kernel ABI's input record: 17 floats, in this order, tightly packed.
struct BrdfInput {
  float n[3], v[3], l[3];
  float albedo[3];
  float roughness, metalness;
  float f0[3];
};
static_assert(sizeof(BrdfInput) == 17 * sizeof(float));
constexpr uint32_t kInputFloats = 17;
constexpr uint32_t kOutputFloats = 3;

struct Category {
  std::string_view name;
  std::string_view description;
  // Vectors the category defines; 0 for an unbounded random stream (the caller picks).
  uint64_t fixedCount;
  BrdfInput (*make)(uint64_t seed, uint64_t index);
};

const std::vector<Category>& categories();
// Throws UserError listing the categories.
const Category& findCategory(std::string_view name);
size_t categoryIndex(std::string_view name);

// The categories `check` runs by default, and how many random vectors.
struct Selection {
  std::vector<size_t> categories;  // indices into categories()
  uint64_t randomCount = 100000;
  uint64_t seed = 1;
};
Selection defaultSelection();

// Iterates (category, index) over a selection in chunks.
class VectorStream {
 public:
  explicit VectorStream(Selection selection);
  uint64_t total() const { return total_; }
  // Fills up to out.size() vectors; returns how many; 0 at the end.
  size_t next(std::span<BrdfInput> out, std::span<uint8_t> categoryOfEach);

 private:
  Selection sel_;
  uint64_t total_ = 0;
  size_t cat_ = 0;
  uint64_t index_ = 0;
};

// f0 of the metallic workflow, mix(0.04, albedo, metalness), in double and rounded once:
// `check --inputs workflow` sets it in every vector.
void applyWorkflow(BrdfInput& in);

// Counter-based random numbers: a pure function of (seed, index, stream), identical on
// every platform (std:: distributions are not).
uint64_t hash64(uint64_t seed, uint64_t index, uint64_t stream);
double uniform01(uint64_t seed, uint64_t index, uint64_t stream);

// CSV with hex-float inputs (exact) and a decimal copy for reading.
std::string toCsvHeader();
std::string toCsvRow(std::string_view category, uint64_t index, const BrdfInput& in);

}  // namespace brdfgen::vectors
