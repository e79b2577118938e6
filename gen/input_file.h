// The one way a command reads a file it is given (an include, a -I file, a scene, a shard, a
// variants list, a golden file, the pipeline cache's index and data): the file is opened
// without blocking and then looked at (fstat on what was opened, so there is no race between
// the check and the read), and anything but a regular file (a FIFO, a device such as
// /dev/zero, a directory, a socket) is refused with one line naming the file and the fix,
// before a byte is read. Each kind of input has its own size cap, and at most cap + 1 bytes
// are ever read, so a file that grows while it is read cannot exhaust memory.
//
// Text kinds are read the same way everywhere: a UTF-8 byte order mark at the start is
// dropped, CRLF line ends become LF (line numbers are unchanged), and a NUL byte is an error
// at its line. Byte kinds (golden files, compared byte for byte; binary caches) are returned
// as they are.
#pragma once
#include <cstddef>
#include <optional>
#include <string>

namespace brdfgen {

enum class InputKind {
  include,        // --include FILE and its nested #include files
  scene,          // --scene FILE (TOML)
  shard,          // merge's results files (JSON)
  variantList,    // compare --variants FILE
  golden,         // golden --check/--update DIR's files (bytes)
  pipelineIndex,  // --pipeline-cache DIR's index (text)
  pipelineData,   // --pipeline-cache DIR's VkPipelineCache data (bytes)
};

struct InputKindInfo {
  const char* what;  // "include", "scene file", ...: how messages name the file
  size_t maxBytes;   // the cap: a larger file is refused, never read whole
  bool text;         // BOM dropped, CRLF to LF, NUL refused
  const char* fix;   // what to give instead, for the messages
};
const InputKindInfo& inputKindInfo(InputKind kind);

// The whole file. UserError, one line: "cannot read WHAT PATH: <errno>; FIX", "WHAT PATH is a
// directory; FIX", "WHAT PATH is not a regular file (a FIFO); FIX", "WHAT PATH is larger than
// CAP; FIX", "PATH:LINE: not text (a NUL byte); FIX".
std::string readInputFile(const std::string& path, InputKind kind);

// The same, but nullopt when nothing is at `path` (ENOENT): for files that may be absent (a
// golden file not yet written, a cache not yet filled).
std::optional<std::string> readInputFileIfExists(const std::string& path, InputKind kind);

}  // namespace brdfgen
