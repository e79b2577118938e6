// Output that is never half-written: text goes to a temporary file next to the target
// and is renamed over it only when complete.
#pragma once
#include <string>
#include <string_view>

namespace brdfgen {

// Throws UserError naming the path and the fix (missing directory, not writable).
void writeFileAtomically(const std::string& path, std::string_view contents);
// The whole file; throws UserError "cannot read <what> <path>: no such file or not readable".
std::string readTextFile(const std::string& path, std::string_view what);

// Creates the directory (and parents) or throws UserError.
void ensureDirectory(const std::string& path);

}  // namespace brdfgen
