#pragma once
// The kernels' parameter structs (cl/params.h) and sky predicate (cl/sky.h) in C++, and the
// small constant tables the kernels read, computed the same way for both backends.
#include <glm/glm.hpp>
#include <vector>

namespace ssao {
#include "params.h"
#include "sky.h"

// `count` unit directions in tangent space (z along the normal), cosine-distributed and
// stratified: a Fibonacci spiral on the unit disk lifted onto the hemisphere (Malley's method),
// so equal weights give the cosine-weighted integral. w = 0.
std::vector<glm::vec4> cosineDirections(int count);

// AO for b = 0..ray_count blocked rays: clamp(brightness * (1 - b / ray_count)^contrast, 0, 1).
// The visibility takes only these values, so the tone curve is applied exactly by lookup.
std::vector<float> toneTable(int ray_count, float brightness, float contrast);

// The tone table of gtao.cl has this many intervals (interpolated linearly).
constexpr int kGtaoToneSteps = 255;

// (cos, sin) of pi * s / count for the slices s = 0..count-1 of gtao.cl: the slices' turns
// from the per-pixel angle, spread evenly over half a circle.
std::vector<float> sliceRotations(int count);

// Spatial weights of the depth-aware blurs, index 0..taps: exp(-i^2 / (2 sigma^2)) with
// sigma = taps / 2.
std::vector<float> blurSpatialWeights(int taps);

// The constant tables a kernel reads besides its parameter struct, derived from the settings
// with the functions above. The planner builds them once, into the pass (frame/passes.hpp);
// both backends read them from there.
struct RaycastTables {
  std::vector<glm::vec4> directions;  // cosineDirections(ray_count)
  std::vector<float> tone;            // toneTable(ray_count, Brightness, Contrast)
};
// The detail path's factor multiplies the toned AO: it has no tone table of its own.
struct DetailTables {
  std::vector<glm::vec4> directions;  // cosineDirections(ray_count)
};
struct GtaoTables {
  std::vector<float> rotations;  // sliceRotations(slice_count)
  std::vector<float> tone;       // toneTable(kGtaoToneSteps, Brightness, Contrast)
};

}  // namespace ssao
