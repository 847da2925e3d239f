#include "test_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "reference/kernels.hpp"

namespace ssao::testing {

std::vector<float> structuredRandomDepth(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<float> d(static_cast<size_t>(width) * height);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float v = 6.0f + 2.0f * std::sin(x * 0.05f) * std::cos(y * 0.07f) + 0.02f * unit(rng);
      if (((x / 9) + (y / 7)) % 3 == 0) v -= 2.5f;  // blocks in front: depth discontinuities
      const float r = unit(rng);
      if (r < 0.02f)
        v = 1e10f;
      else if (r < 0.025f)
        v = nan;
      else if (r < 0.03f)
        v = inf;
      else if (r < 0.033f)
        v = 0.0f;
      else if (r < 0.036f)
        v = -1.0f;
      d[y * width + x] = v;
    }
  }
  return d;
}

std::vector<float> skyWithIslands(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> column(0, width - 1), row(0, height - 1);
  std::vector<float> d(static_cast<size_t>(width) * height, 1e10f);
  const std::vector<float> ground = structuredRandomDepth(width, height, seed + 1);
  for (int island = 0; island < 12; ++island) {
    const int x0 = column(rng), y0 = row(rng), side = island % 3 == 0 ? 6 : 1;
    for (int y = y0; y < std::min(height, y0 + side); ++y)
      for (int x = x0; x < std::min(width, x0 + side); ++x)
        d[y * width + x] = ground[y * width + x];
  }
  return d;
}

std::vector<float> surfaceTilesOf(const ScreenParams& s, const std::vector<float>& depth) {
  const SurfaceTilesParams p = surfaceTilesParams(s);
  std::vector<float> tiles(static_cast<size_t>(p.tiles_x) * p.tiles_y);
  reference::surfaceTiles(p, depth.data(), tiles.data());
  return tiles;
}

std::vector<float> rayDepthOf(const ScreenParams& s, const std::vector<float>& depth) {
  std::vector<float> ray_depth(SSAO_RAY_DEPTH_COUNT(s.width, s.height));
  reference::rayDepth({s}, depth.data(), ray_depth.data());
  return ray_depth;
}

std::vector<glm::vec3> randomNormals(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<glm::vec3> n(static_cast<size_t>(width) * height);
  for (auto& v : n) {
    v = glm::normalize(glm::vec3(g(rng), g(rng), g(rng)));
    const float r = unit(rng);
    if (r < 0.02f)
      v = glm::vec3(0.0f);
    else if (r < 0.03f)
      v = glm::vec3(std::numeric_limits<float>::quiet_NaN());
  }
  return n;
}

std::vector<float> noisy(const std::vector<float>& v, float sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, sigma);
  std::vector<float> out(v);
  for (float& x : out) x = std::clamp(x + noise(rng), 0.0f, 1.0f);
  return out;
}

ScreenParams testScreen(int width, int height) {
  const float t = std::tan(glm::radians(30.0f));
  return {width, height, t, t * height / width, 0, kDefaultSkyDepth};
}

}  // namespace ssao::testing
