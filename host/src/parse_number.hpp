#pragma once
#include <string>

namespace ssao {

// Whole-string number parsing for user input: "1.5x", "", "nan" and out-of-range values throw
// ssao::Error("<what>: '<text>' is not a ...").
double parseReal(const std::string& text, const std::string& what);
long parseInteger(const std::string& text, const std::string& what);

}  // namespace ssao
