// One error type for everything a user can get wrong (bad key, bad file, no driver).
// The CLI prints what() on one line and exits with status 2; the message must name
// the problem and the fix.
#pragma once
#include <stdexcept>
#include <string>

namespace brdfgen {

class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace brdfgen
