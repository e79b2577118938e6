// glslang (GLSL and HLSL front ends) and SPIRV-Tools, in-process: source -> SPIR-V ->
// validated, optionally optimized and disassembled. Compilation errors are UserErrors
// carrying the front end's or the validator's message.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "model/error.h"
#include "model/syntax.h"

namespace brdfgen {

enum class Stage { compute, fragment, vertex };

struct CompileRequest {
  Language lang = Language::glsl;
  Stage stage = Stage::compute;
  std::string source;            // a complete shader (wrapper + include text)
  std::string label = "shader";  // names the shader in error messages
  // Virtual files for #include "name" (GLSL) / #include "name" (HLSL), resolvable from
  // `source` only (not from one another).
  std::map<std::string, std::string> includes;
  // The user's include (check --include FILE -I DIR): the virtual include `name` is shown
  // as `path` in errors, and its own #include "x" resolve inside `dirs` only, bounded in
  // depth and free of cycles (gen/include_file.h).
  struct UserFile {
    std::string name, path;
    std::vector<std::string> dirs;
  };
  std::optional<UserFile> userFile;
  // HLSL: half/min16float as 16-bit types (DXC's -enable-16bit-types). Off, they are
  // 32-bit floats with RelaxedPrecision, as DXC compiles them by default.
  bool hlsl16BitTypes = true;
};

// A front-end error, located: the file glslang names (a virtual include's shown name, a
// nested include's path, or the label) and its line (0 when glslang gives none).
class CompileError : public UserError {
 public:
  CompileError(const std::string& what, std::string file, int line, std::string message)
      : UserError(what), file(std::move(file)), line(line), message(std::move(message)) {}
  std::string file;
  int line;
  std::string message;  // glslang's text after the location
};

struct SpirvModule {
  std::vector<uint32_t> words;
  double compileMs = 0;  // front end + SPIR-V generation
  double validateMs = 0;
  // The user's nested includes that were read (shown path, text), in order.
  std::vector<std::pair<std::string, std::string>> nestedFiles;
};

// Vulkan 1.1 / SPIR-V 1.3 for both languages: glslang's HLSL front end emits
// BufferBlock decorations, which SPIR-V 1.4 and later reject.
SpirvModule compile(const CompileRequest& request);

// glslang builds a language's built-in symbol tables (every built-in function of its version,
// for every stage) on that language's first compile in a process: about 0.1 s of CPU on one
// thread, most of a first check's setup. A CompilerWarmUp builds them for `languages` (WGSL is
// skipped: glslang does not read it) on a thread of its own while the caller does something
// else, such as opening its device. A compile that starts before they are built waits for them
// (glslang builds them under its own lock), one that starts later finds them built; the SPIR-V
// is the same either way. A failure there is dropped: the caller's own compile reports it.
// Start one after any fork (cli/compile_first.h): a child forked while this thread holds
// glslang's lock would wait on it for ever. The destructor waits for the thread.
class CompilerWarmUp {
 public:
  explicit CompilerWarmUp(std::vector<Language> languages);
  ~CompilerWarmUp();
  CompilerWarmUp(const CompilerWarmUp&) = delete;
  CompilerWarmUp& operator=(const CompilerWarmUp&) = delete;

 private:
  std::thread thread_;
};

// SPIRV-Tools validation for the Vulkan 1.1 environment; throws UserError with the
// validator's first message.
void validate(const std::vector<uint32_t>& words, const std::string& label);

// spirv-opt's performance recipe (-O), then validated again.
std::vector<uint32_t> optimize(const std::vector<uint32_t>& words, const std::string& label);

// Module-scope variables a shader shares with the outside (every storage class but
// Function and Private: buffers, uniforms, samplers, images, push constants, inputs,
// outputs, workgroup memory), read from the SPIR-V.
struct InterfaceVariable {
  std::string name;                      // OpName of the variable; for a nameless block, its type's
  std::string storageClass;              // "Uniform", "PushConstant", "Input", ...
  std::vector<std::string> memberNames;  // of a block, for locating `$Global` members
  bool operator==(const InterfaceVariable& o) const { return name == o.name && storageClass == o.storageClass; }
};
struct ModuleInterface {
  std::vector<InterfaceVariable> variables;
  std::vector<std::string> entryPoints;
};
ModuleInterface moduleInterface(const std::vector<uint32_t>& words);

std::string disassemble(const std::vector<uint32_t>& words);

// Static cost of a module: instructions by kind, counted in every function.
struct InstructionCounts {
  int total = 0;
  int arithmetic = 0;      // OpF*, OpI*, OpDot, OpVectorTimesScalar, conversions ...
  int transcendental = 0;  // GLSL.std.450 exp/log/pow/sqrt/inversesqrt/sin/cos/...
  int branch = 0;          // OpBranch*, OpSelect, OpPhi, OpSwitch
  int other = 0;
  // Subsets of the above, for costs that weigh them apart (recommend's static cost): a division or
  // square root is an SFU operation on GPUs (a reciprocal, then a multiply), not a plain FMA slot.
  int division = 0;  // OpFDiv, OpFRem, OpFMod, OpSDiv, OpUDiv, OpSRem, OpSMod, OpUMod (in arithmetic)
  int sqrt = 0;      // GLSL.std.450 Sqrt, InverseSqrt, Length, Normalize (in transcendental)
};
InstructionCounts countInstructions(const std::vector<uint32_t>& words);

}  // namespace brdfgen
