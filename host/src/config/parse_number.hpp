#pragma once
#include <string>

namespace ssao {

// Whole-string number parsing for all user input (--set, command-line options, bench flags):
// "1.5x", "", " 1", "nan" and out-of-range values throw
// ssao::Error("<what>: '<text>' is not a ...").
double parseReal(const std::string& text, const std::string& what);
long parseInteger(const std::string& text, const std::string& what);
// The same, and within [min, max]: "<what>: '<text>' is not an integer in [min, max]".
long parseInteger(const std::string& text, const std::string& what, long min, long max);

}  // namespace ssao
