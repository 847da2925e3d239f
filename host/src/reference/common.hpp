#pragma once
// The helpers more than one of the reference kernels (host/src/reference/*.cpp) uses: the
// conventions of cl/screen.h, the half-resolution taps of cl/half_resolution.h and the 1-D pass
// axes of cl/pass_axis.h. Private to the reference.
#include <algorithm>
#include <array>
#include <glm/glm.hpp>

#include "frame/params.hpp"

namespace ssao::reference {

#include "pass_axis.h"  // shared verbatim

inline bool isSurface(float d, float sky_depth) {
  return ssao_is_surface(d, sky_depth);
}

// Whether pixel (x, y)'s tile of cl/tiles.cl holds a surface.
inline bool tileHasSurface(const float* tiles, int width, int x, int y) {
  const int tiles_x = ssao_tile_count(width, SSAO_TILE_WIDTH);
  return tiles[(y / SSAO_TILE_HEIGHT) * tiles_x + x / SSAO_TILE_WIDTH] != 0.0f;
}

inline glm::vec2 scaleOf(const ScreenParams& s) {
  return {s.scale_x, s.scale_y};
}

inline glm::vec3 viewPosition(const ScreenParams& s, float px, float py, float depth) {
  const glm::vec2 ndc(2.0f * px / s.width - 1.0f, 1.0f - 2.0f * py / s.height);
  const glm::vec2 xy = ndc * scaleOf(s) * (s.ortho ? 1.0f : depth);
  return {xy.x, xy.y, -depth};
}

inline glm::vec3 towardsEye(const ScreenParams& s, const glm::vec3& p) {
  return s.ortho ? glm::vec3(0, 0, 1) : glm::normalize(-p);
}

// cl/half_resolution.h's SSAO_HALF_NEIGHBOURS: the 2 x 2 half pixels full pixel (x, y)
// interpolates, with their bilinear weights; odd pixels halfway to the next half pixel, or past the
// last one extrapolated from the one before.
struct HalfTap {
  int hx, hy;
  float weight;
};

inline std::array<HalfTap, 4> halfTaps(int x, int y, int half_width, int half_height) {
  auto between = [](int full, int half_extent, int* h1, float* f) {
    const int h0 = full / 2;
    const bool next = h0 + 1 < half_extent;
    *h1 = full % 2 ? (next ? h0 + 1 : std::max(h0 - 1, 0)) : h0;
    *f = full % 2 && *h1 != h0 ? (next ? 0.5f : -0.5f) : 0.0f;
    return h0;
  };
  int hx1 = 0, hy1 = 0;
  float fx = 0, fy = 0;
  const int hx0 = between(x, half_width, &hx1, &fx);
  const int hy0 = between(y, half_height, &hy1, &fy);
  return {HalfTap{hx0, hy0, (1 - fx) * (1 - fy)}, HalfTap{hx1, hy0, fx * (1 - fy)},
          HalfTap{hx0, hy1, (1 - fx) * fy}, HalfTap{hx1, hy1, fx * fy}};
}

}  // namespace ssao::reference
