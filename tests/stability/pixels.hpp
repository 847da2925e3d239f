#pragma once
// Pixel sets of a frame and statistics over them, for the figures of the stability cases.
#include <cstdint>
#include <functional>
#include <vector>

#include "suite.hpp"

namespace ssao::stability {

using Mask = std::vector<uint8_t>;

// Geometry minus silhouettes, as compareAO scores its "interior".
Mask interiorMask(const Frame& frame);

// Geometry pixels whose 3 x 3 neighbourhood shows the same object (and no sky).
Mask awayFromEdges(const Frame& frame);

// Chebyshev distance in pixels from each pixel i to the nearest pixel j with is_source(i, j),
// looked for up to `max_distance` (none that near: max_distance + 1).
std::vector<int> distanceTo(int width, int height,
                            const std::function<bool(size_t, size_t)>& is_source, int max_distance);

// Background pixels (geometry) within [min_px, max_px] of a foreground silhouette: a pixel whose
// depth is below `ratio` times theirs.
Mask backgroundBand(const Frame& frame, int min_px, int max_px, float ratio = 0.7f);

// Mean of f(i) over the pixels of `mask` (NaN when it is empty).
double meanOver(const Mask& mask, const std::function<double(size_t)>& f);
size_t count(const Mask& mask);

// mask && f(i), pixel by pixel.
Mask where(const Mask& mask, const std::function<bool(size_t)>& f);

}  // namespace ssao::stability
