#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "frame/plan.hpp"

namespace ssao::testing {

// A reproducible depth buffer that exercises every branch: smooth slopes, step
// discontinuities, sky (1e10), and invalid depths (NaN, +Inf, 0, negative).
std::vector<float> structuredRandomDepth(int width, int height, unsigned seed);

// Sky (1e10) but for islands of surface: single pixels and a few small patches, so that most
// tiles of cl/tiles.cl hold sky alone and some one surface pixel.
std::vector<float> skyWithIslands(int width, int height, unsigned seed);

// The surface tiles of `depth` (reference::surfaceTiles), what the ray casting and the horizon
// search read beside it.
std::vector<float> surfaceTilesOf(const ScreenParams& s, const std::vector<float>& depth);

// The sampling's depth of `depth` (reference::rayDepth): what the ray casting and the horizon
// search read instead of it, with its border.
std::vector<float> rayDepthOf(const ScreenParams& s, const std::vector<float>& depth);

// Reproducible random unit-or-invalid normals (some zero or NaN, to hit the fallback).
std::vector<glm::vec3> randomNormals(int width, int height, unsigned seed);

// `v` with Gaussian noise of deviation `sigma` added (reproducible for a seed), clamped to
// [0, 1]: a candidate AO image to compare with `v`.
std::vector<float> noisy(const std::vector<float>& v, float sigma, unsigned seed);

// Perspective screen with a 60 degree horizontal field of view.
ScreenParams testScreen(int width, int height);

}  // namespace ssao::testing
