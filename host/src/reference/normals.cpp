#include <cmath>

#include "reference/common.hpp"
#include "reference/kernels.hpp"

namespace ssao::reference {
namespace {

// The one-sided difference towards the neighbour nearer in depth (see cl/normals.cl).
bool pickTangent(const ScreenParams& s, const float* depth, int x, int y, int dx, int dy,
                 glm::vec3* tangent) {
  const float d0 = depth[y * s.width + x];
  const glm::vec3 p0 = viewPosition(s, x + 0.5f, y + 0.5f, d0);
  auto neighbour = [&](int sign, float* d) {
    const int nx = x + sign * dx, ny = y + sign * dy;
    if (nx < 0 || nx >= s.width || ny < 0 || ny >= s.height) return false;
    *d = depth[ny * s.width + nx];
    return isSurface(*d, s.sky_depth);
  };
  float d_lo = 0, d_hi = 0;
  const bool ok_lo = neighbour(-1, &d_lo), ok_hi = neighbour(+1, &d_hi);
  if (!ok_lo && !ok_hi) return false;
  const bool use_hi = ok_hi && (!ok_lo || std::fabs(d_hi - d0) < std::fabs(d_lo - d0));
  if (use_hi)
    *tangent = viewPosition(s, x + dx + 0.5f, y + dy + 0.5f, d_hi) - p0;
  else
    *tangent = p0 - viewPosition(s, x - dx + 0.5f, y - dy + 0.5f, d_lo);
  return true;
}

}  // namespace

void normals(const NormalsParams& p, const float* depth, const glm::vec3* normals_in,
             const float* tiles, glm::vec3* out) {
  const ScreenParams& s = p.screen;
  glm::mat3 to_view;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) to_view[c][r] = p.to_view[3 * r + c];
  for (int y = 0; y < s.height; ++y) {
    for (int x = 0; x < s.width; ++x) {
      const int idx = y * s.width + x;
      const float d0 = depth[idx];
      if (!tileHasSurface(tiles, s.width, x, y) || !isSurface(d0, s.sky_depth)) {
        out[idx] = {0, 0, 1};
        continue;
      }
      const glm::vec3 p0 = viewPosition(s, x + 0.5f, y + 0.5f, d0);
      const glm::vec3 to_eye = towardsEye(s, p0);
      glm::vec3 n(0.0f);
      bool have = false;
      if (p.has_input && normals_in) {
        const glm::vec3 v = to_view * normals_in[idx];
        const float len2 = glm::dot(v, v);
        have = len2 > 1e-12f && len2 < 1e30f;
        if (have) n = v / std::sqrt(len2);
      }
      if (!have) {
        glm::vec3 tx, ty;
        // Rows grow downwards and view +Y upwards: the vertical "high" neighbour is row y - 1.
        const bool ok_x = pickTangent(s, depth, x, y, 1, 0, &tx);
        const bool ok_y = pickTangent(s, depth, x, y, 0, -1, &ty);  // both tangents, always
        const bool ok = ok_x && ok_y;
        const glm::vec3 c = glm::cross(tx, ty);
        n = ok && glm::dot(c, c) > 0.0f ? glm::normalize(c) : to_eye;
      }
      if (glm::dot(n, to_eye) < 0.0f) n = -n;
      out[idx] = n;
    }
  }
}

}  // namespace ssao::reference
