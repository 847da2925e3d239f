#include "pixels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssao/compare.hpp"

namespace ssao::stability {

Mask interiorMask(const Frame& frame) {
  const SceneRender& r = frame.render;
  Mask geometry = geometryMask(r.width, r.height, r.depth);
  const Mask silhouette = silhouetteMask(r.width, r.height, r.depth);
  for (size_t i = 0; i < geometry.size(); ++i) geometry[i] = geometry[i] && !silhouette[i];
  return geometry;
}

Mask awayFromEdges(const Frame& frame) {
  const SceneRender& r = frame.render;
  const Mask geometry = geometryMask(r.width, r.height, r.depth);
  const std::vector<int> d = distanceTo(
      r.width, r.height,
      [&](size_t i, size_t j) { return !geometry[j] || r.object_id[j] != r.object_id[i]; }, 1);
  Mask away(geometry.size(), 0);
  for (size_t i = 0; i < away.size(); ++i) away[i] = geometry[i] && d[i] > 1;
  return away;
}

std::vector<int> distanceTo(int width, int height,
                            const std::function<bool(size_t, size_t)>& is_source,
                            int max_distance) {
  std::vector<int> d(static_cast<size_t>(width) * height, max_distance + 1);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * width + x;
      int best = max_distance + 1;
      for (int dy = -max_distance; dy <= max_distance; ++dy)
        for (int dx = -max_distance; dx <= max_distance; ++dx) {
          const int sx = x + dx, sy = y + dy, dist = std::max(std::abs(dx), std::abs(dy));
          if (dist >= best || sx < 0 || sy < 0 || sx >= width || sy >= height) continue;
          if (is_source(i, static_cast<size_t>(sy) * width + sx)) best = dist;
        }
      d[i] = best;
    }
  return d;
}

Mask backgroundBand(const Frame& frame, int min_px, int max_px, float ratio) {
  const SceneRender& r = frame.render;
  const Mask geometry = geometryMask(r.width, r.height, r.depth);
  const std::vector<int> d = distanceTo(
      r.width, r.height,
      [&](size_t i, size_t j) {
        return geometry[i] && geometry[j] && r.depth[j] < ratio * r.depth[i];
      },
      max_px);
  Mask band(geometry.size(), 0);
  for (size_t i = 0; i < band.size(); ++i)
    band[i] = geometry[i] && d[i] >= min_px && d[i] <= max_px;
  return band;
}

double meanOver(const Mask& mask, const std::function<double(size_t)>& f) {
  double sum = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) sum += f(i), ++n;
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

size_t count(const Mask& mask) {
  return static_cast<size_t>(std::count(mask.begin(), mask.end(), uint8_t{1}));
}

Mask where(const Mask& mask, const std::function<bool(size_t)>& f) {
  Mask out(mask.size(), 0);
  for (size_t i = 0; i < mask.size(); ++i) out[i] = mask[i] && f(i);
  return out;
}

}  // namespace ssao::stability
