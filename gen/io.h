// Output that is never half-written: text goes to a temporary file next to the target
// and is renamed over it only when complete.
#pragma once
#include <string>
#include <string_view>

namespace brdfgen {

// Throws UserError naming the path and the fix (missing directory, not writable).
void writeFileAtomically(const std::string& path, std::string_view contents);
// Creates the directory (and parents) or throws UserError.
void ensureDirectory(const std::string& path);

}  // namespace brdfgen
