#pragma once
#include <stdexcept>
#include <string>

#include "ssao/export.hpp"

SSAO_PUBLIC_BEGIN
namespace ssao {

// Every failure inside the library is an ssao::Error with a one-line, user-facing message;
// the CLI turns it into an exit code.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A message of other libraries (OpenEXR, OpenCL build logs) on one line: line breaks become
// spaces, trailing spaces go.
inline std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace ssao
SSAO_PUBLIC_END
