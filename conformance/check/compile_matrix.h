// Compiling many variants at once: each key's include is emitted for every target
// and its check kernel compiled with glslang and validated with SPIRV-Tools for Vulkan, as
// `brdfgen emit` checks one include, on a pool of threads. glslang is thread-safe per
// TShader/TProgram once InitializeProcess has run (gen/compiler.cpp runs it once), and each
// compile builds its own SPIRV-Tools context; conformance/tests/test_compile_matrix.cpp
// checks that parallel and serial compiles give the same SPIR-V.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "conformance/variant_under_test.h"
#include "model/syntax.h"
#include "model/variant_key.h"

namespace brdfgen::conformance {

// glsl fp32, glsl fp16, hlsl fp32, hlsl fp16.
std::vector<Target> allTargets();

struct CompileFailure {
  VariantKey key;
  Target target;
  std::string message;  // one line: the front end's or validator's first message
};

struct CompileSummary {
  size_t shaders = 0;                    // keys x targets attempted
  std::vector<CompileFailure> failures;  // in key order, then target order
  double seconds = 0;                    // wall clock
  unsigned threads = 1;
};

// threads == 0: std::thread::hardware_concurrency(). `progress(done, total)` (optional) is
// called on the calling thread a few times a second while the workers run.
CompileSummary compileKeys(const std::vector<VariantKey>& keys, const std::vector<Target>& targets,
                           unsigned threads = 0, const std::function<void(size_t done, size_t total)>& progress = {});

// One include, one target: the SPIR-V of its check kernel (throws UserError on failure).
std::vector<uint32_t> compileVariant(const VariantKey& key, Target target);

}  // namespace brdfgen::conformance
