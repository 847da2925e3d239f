#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <utility>
#include <vector>

// Random numbers and hemisphere sampling for the ground-truth AO. Everything is seeded from
// the pixel index and the user's seed, so a render does not depend on the thread count.
namespace ssao::scene {

inline uint64_t splitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// PCG32 (O'Neill, XSH RR variant).
class Pcg32 {
 public:
  Pcg32(uint64_t pixel, uint32_t seed) {
    const uint64_t key = (static_cast<uint64_t>(seed) << 40) ^ pixel;
    inc_ = (splitMix64(key ^ 0x5851f42d4c957f2dull) << 1) | 1u;
    state_ = 0;
    next();
    state_ += splitMix64(key);
    next();
  }
  uint32_t next() {
    const uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    const uint32_t xorshifted = static_cast<uint32_t>(((old >> 18) ^ old) >> 27);
    const uint32_t rot = static_cast<uint32_t>(old >> 59);
    return (xorshifted >> rot) | (xorshifted << ((32 - rot) & 31));
  }
  // Uniform in [0, 1): 24 random bits, so the float never rounds up to 1.
  float uniform() { return static_cast<float>(next() >> 8) * (1.0f / 16777216.0f); }
  // Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; the bias is below 2^-32 n).
  uint32_t below(uint32_t n) {
    return static_cast<uint32_t>((static_cast<uint64_t>(next()) * n) >> 32);
  }

 private:
  uint64_t state_, inc_;
};

// `count` stratified points in [0, 1)^2: a jittered k x k grid when count = k^2, else a Latin
// hypercube (one point per row and per column of a count x count grid).
inline void stratifiedPoints(Pcg32& rng, int count, std::vector<glm::vec2>& out,
                             std::vector<uint32_t>& scratch) {
  out.resize(count);
  const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(count))));
  if (k * k == count) {
    const float cell = 1.0f / k;
    for (int j = 0; j < k; ++j)
      for (int i = 0; i < k; ++i)
        out[j * k + i] = glm::vec2((i + rng.uniform()) * cell, (j + rng.uniform()) * cell);
    return;
  }
  scratch.resize(count);
  for (int i = 0; i < count; ++i) scratch[i] = static_cast<uint32_t>(i);
  for (int i = count - 1; i > 0; --i) std::swap(scratch[i], scratch[rng.below(i + 1)]);
  const float cell = 1.0f / count;
  for (int i = 0; i < count; ++i)
    out[i] = glm::vec2((i + rng.uniform()) * cell, (scratch[i] + rng.uniform()) * cell);
}

// Shirley and Chiu's concentric map of the unit square onto the unit disk: it keeps strata
// compact, so stratification survives the mapping.
inline glm::vec2 concentricDisk(const glm::vec2& u) {
  const float a = 2.0f * u.x - 1.0f, b = 2.0f * u.y - 1.0f;
  if (a == 0.0f && b == 0.0f) return glm::vec2(0.0f);
  constexpr float kQuarterPi = 0.785398163f;
  float r, phi;
  if (std::fabs(a) > std::fabs(b)) {
    r = a;
    phi = kQuarterPi * (b / a);
  } else {
    r = b;
    phi = 2.0f * kQuarterPi - kQuarterPi * (a / b);
  }
  return glm::vec2(r * std::cos(phi), r * std::sin(phi));
}

// Malley's method: a uniform point on the disk lifted to the hemisphere is cosine-distributed.
// Returns the direction in the frame (t, b, n).
inline glm::vec3 cosineHemisphere(const glm::vec2& u) {
  const glm::vec2 d = concentricDisk(u);
  return glm::vec3(d.x, d.y, std::sqrt(std::max(0.0f, 1.0f - glm::dot(d, d))));
}

// Orthonormal t, b with n (Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
inline void tangentFrame(const glm::vec3& n, glm::vec3* t, glm::vec3* b) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float c = n.x * n.y * a;
  *t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
  *b = glm::vec3(c, sign + n.y * n.y * a, -n.y);
}

}  // namespace ssao::scene
