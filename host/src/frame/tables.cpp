#include <algorithm>
#include <cmath>

#include "frame/params.hpp"

namespace ssao {

std::vector<glm::vec4> cosineDirections(int count) {
  const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
  std::vector<glm::vec4> dirs;
  dirs.reserve(count);
  for (int i = 0; i < count; ++i) {
    const double r2 = (i + 0.5) / count;  // equal-area rings on the disk
    const double r = std::sqrt(r2);
    const double phi = i * golden_angle;
    dirs.emplace_back(static_cast<float>(r * std::cos(phi)), static_cast<float>(r * std::sin(phi)),
                      static_cast<float>(std::sqrt(1.0 - r2)), 0.0f);
  }
  return dirs;
}

std::vector<float> toneTable(int ray_count, float brightness, float contrast) {
  std::vector<float> table;
  for (int b = 0; b <= ray_count; ++b) {
    const double visibility = 1.0 - static_cast<double>(b) / ray_count;
    const double v = brightness * std::pow(visibility, static_cast<double>(contrast));
    table.push_back(static_cast<float>(std::clamp(v, 0.0, 1.0)));
  }
  return table;
}

std::vector<float> sliceRotations(int count) {
  std::vector<float> table;
  for (int s = 0; s < count; ++s) {
    const double a = M_PI * s / count;
    table.push_back(static_cast<float>(std::cos(a)));
    table.push_back(static_cast<float>(std::sin(a)));
  }
  return table;
}

std::vector<float> blurSpatialWeights(int taps) {
  const double sigma = 0.5 * taps;
  std::vector<float> w;
  for (int i = 0; i <= taps; ++i)
    w.push_back(static_cast<float>(std::exp(-i * i / (2 * sigma * sigma))));
  return w;
}

}  // namespace ssao
