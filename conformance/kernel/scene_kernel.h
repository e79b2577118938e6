// Compute kernels around a scene include (gen/specialize.h): one brdf_shade per shading
// point, the point and its lights read from one record, so the unspecialized and the
// specialized include of a scene run on the same records and can be compared value for
// value, against each other and against the reference (model/brdf_shade.h).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "conformance/backends/backend.h"
#include "conformance/judge/verdict.h"
#include "gen/compiler.h"
#include "gen/scene.h"
#include "gen/specialize.h"
#include "model/format.h"

namespace brdfgen::conformance {

// Record (32-bit floats): n[3] v[3] position[3] albedo[3] roughness metalness f0[3], then
// 16 floats per light of the scene in orderedLights() order, laid out as brdf_Light. The
// fixed lights are in the record too (with the scene's values): the unspecialized include
// reads them, the specialized one has them as literals. In fp16 the surface fields are
// rounded to 16 bits as a host would store them; position and the lights stay 32-bit.

constexpr uint32_t kSurfaceFloats = 17;
constexpr uint32_t kLightFloats = 16;
uint32_t sceneRecordFloats(const Scene& scene);

// The push-constant seed both kernels get: the generic interface's light counts (directional
// | point << 8 | spot << 16), so the unspecialized kernel learns them at run time.
uint32_t sceneSeed(const Scene& scene);

// timingTable: when set (one record), the kernel reads no input buffer, for Program::time
// (which binds none): every invocation takes that record with each value jittered by up to
// +1% from a hash of the invocation, so no input is a compile-time constant.
std::string sceneKernelSource(const Scene& scene, const SceneInclude& include, const std::string& includeName,
                              const std::vector<float>* timingTable = nullptr);
backends::KernelSource buildSceneKernel(const Scene& scene, const SceneInclude& include, const std::string& label,
                                        const std::vector<float>* timingTable = nullptr);

// Static cost of the scene kernel: SPIR-V after spirv-opt -O.
InstructionCounts sceneKernelCost(const Scene& scene, const SceneInclude& include);

// `count` records drawn from the scene's domain (material facts, the fixed lights, run-time
// lights placed around the shading point), rounded as the host uploads them.
std::vector<float> sceneRecords(const Scene& scene, Precision precision, uint64_t count, uint64_t seed);

// Sets the light `index` (orderedLights() order) of a record.
struct LightValues {
  std::array<double, 3> positionOrDirection{}, color{1, 1, 1}, direction{0, 0, -1};
  double intensity = 1, range = 1, cosInner = 1, cosOuter = 0;
};
void setLight(const Scene& scene, float* record, size_t index, const LightValues& light);

// Runs the scene kernel of `include` over `records` (sceneRecords layout); 3 floats per record.
std::vector<float> runScene(backends::Backend& backend, const Scene& scene, const SceneInclude& include,
                            const std::vector<float>& records);

// Device time of the unspecialized and the specialized include side by side: the timing
// kernels (records from a constant table, Program::time) of both are dispatched in alternating
// rounds of `repeats`, and the medians compared. Times in nanoseconds per dispatch of
// `invocations`; empty when the device cannot time.
struct SceneTiming {
  std::vector<double> generic, specialized;
  double genericMedian = 0, specializedMedian = 0;
};
SceneTiming timeScene(backends::Backend& backend, const Scene& scene, const SceneInclude& generic,
                      const SceneInclude& specialized, uint32_t invocations = 1 << 16, int rounds = 5, int repeats = 5);

// `compare --scene`: the unspecialized and the specialized include side by side — static cost,
// agreement with the model and with each other on `vectors` records of the scene's domain,
// and run time — and what the specialization left out.
struct SceneComparison {
  std::string scene, lang, precision, device;
  InstructionCounts genericCost, specializedCost;
  uint64_t vectors = 0, identical = 0;
  uint64_t genericFail = 0, genericWarn = 0, specializedFail = 0, specializedWarn = 0;
  double maxRelError = 0;  // specialized against the model
  SceneTiming timing;
  std::vector<Removal> removed;
  bool exact = false;
};
SceneComparison compareScene(backends::Backend& backend, const Scene& scene, Language lang, Precision precision,
                             uint64_t vectors = 4096, uint64_t seed = 1);
std::string formatSceneComparison(const SceneComparison& c);

struct SceneJudgement {
  Verdict verdict = Verdict::pass;
  bool deviceNonFinite = false, modelNonFinite = false;
  double relError = 0;
  std::array<double, 3> reference{}, lo{}, hi{};
};
// The reference (the model and the interval) of one record, and the verdict on `device`.
SceneJudgement judgeScene(const Scene& scene, const VariantKey& resolvedKey, Precision precision, const float* record,
                          const float device[3]);

}  // namespace brdfgen::conformance
