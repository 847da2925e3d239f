#include "config/parse_number.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "ssao/error.hpp"

namespace ssao {
namespace {

// strtod/strtol skip leading white space; a whole-string parse does not.
bool startsWell(const std::string& text) {
  return !text.empty() && !std::isspace(static_cast<unsigned char>(text[0]));
}

}  // namespace

double parseReal(const std::string& text, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (!startsWell(text) || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw Error(what + ": '" + text + "' is not a finite number");
  return v;
}

long parseInteger(const std::string& text, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (!startsWell(text) || *end != '\0' || errno == ERANGE)
    throw Error(what + ": '" + text + "' is not an integer");
  return v;
}

long parseInteger(const std::string& text, const std::string& what, long min, long max) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (!startsWell(text) || *end != '\0' || errno == ERANGE || v < min || v > max)
    throw Error(what + ": '" + text + "' is not an integer in [" + std::to_string(min) + ", " +
                std::to_string(max) + "]");
  return v;
}

}  // namespace ssao
