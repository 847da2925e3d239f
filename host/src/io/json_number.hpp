#pragma once
#include <cstdio>
#include <cstdlib>

namespace ssao {

// Shortest decimal that reads back as the same float, so JSON shows 0.05 and not
// 0.05000000074505806, and a round trip is exact.
inline double shortestDouble(float value) {
  char text[32];
  for (int digits = 6; digits < 9; ++digits) {
    std::snprintf(text, sizeof(text), "%.*g", digits, static_cast<double>(value));
    if (std::strtof(text, nullptr) == value) return std::strtod(text, nullptr);
  }
  return static_cast<double>(value);
}

}  // namespace ssao
