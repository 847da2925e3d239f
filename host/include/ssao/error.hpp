#pragma once
#include <stdexcept>

namespace ssao {

// Every failure inside the library is an ssao::Error with a one-line, user-facing message;
// the CLI turns it into an exit code.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace ssao
