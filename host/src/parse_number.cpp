#include "parse_number.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "ssao/error.hpp"

namespace ssao {

double parseReal(const std::string& text, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw Error(what + ": '" + text + "' is not a finite number");
  return v;
}

long parseInteger(const std::string& text, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
    throw Error(what + ": '" + text + "' is not an integer");
  return v;
}

}  // namespace ssao
