#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ssao/effect.hpp"
#include "ssao/export.hpp"

SSAO_PUBLIC_BEGIN
namespace ssao {

// Accuracy of an AO image (the candidate) against a ground truth (the reference), both with
// 1 = open and 0 = occluded, on the pixels that show geometry in a depth buffer of the same
// size (row 0 = top).
//
// Masks:
// - geometry: depth finite, > 0 and < sky_depth. Sky is masked by depth, never by AO value:
//   Cycles writes AO 0 on the sky.
// - silhouette: a geometry pixel with, among its up to 8 in-image neighbours, a sky pixel or a
//   geometry pixel whose depth differs from its own by more than silhouette_jump times its own
//   depth. Screen-space AO cannot be right there (a depth buffer has one layer) and the
//   reference is itself averaged across the edge, so those pixels are scored on their own.
// - interior: geometry minus silhouette.
// A pixel whose candidate or reference value is not finite is left out of every metric (it is
// counted in Comparison's nonfinite counts instead), so no metric is ever NaN.
struct CompareOptions {
  float sky_depth = kDefaultSkyDepth;
  float silhouette_jump = 0.05f;  // relative depth jump that makes a silhouette
  float occluded_below = 0.9f;    // reference < this: the pixel counts as occluded
  float open_above = 0.98f;       // reference > this: the pixel counts as open
};

// Metrics over one set of pixels; e = candidate - reference. Every optional is empty when its
// set has no pixels.
struct AOMetrics {
  size_t pixels = 0;
  size_t pixels_occluded = 0;          // reference < occluded_below
  size_t pixels_open = 0;              // reference > open_above
  std::optional<double> rmse;          // sqrt(mean e^2)
  std::optional<double> mae;           // mean |e|
  std::optional<double> bias;          // mean e: < 0 the candidate is too dark
  std::optional<double> mae_occluded;  // mean |e| over the occluded pixels
  std::optional<double> mae_open;      // mean |e| over the open pixels: false occlusion
  std::optional<double> psnr;          // 10 log10(1 / mean e^2), peak 1; +inf when the images agree
  std::optional<double> ssim;          // mean SSIM of the windows centred on the set (see below)
};

// SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) with their standard parameters: a Gaussian
// window of 11x11 taps, sigma 1.5, C1 = (0.01)^2, C2 = (0.03)^2 for a dynamic range of 1. It
// is computed over the whole image, with sky pixels set to 1 in both images (AO of the sky is 1
// by definition, whatever the renderer stored) and a non-finite value replaced by the other
// image's value (1 if both are non-finite), and averaged over the windows centred on the
// pixels of the set. At the image border the window is cut to the image and its weights
// renormalised, so every pixel has a window.
constexpr int kSsimRadius = 5;
constexpr double kSsimSigma = 1.5;
constexpr double kSsimC1 = 0.01 * 0.01;
constexpr double kSsimC2 = 0.03 * 0.03;

struct Comparison {
  int width = 0;
  int height = 0;
  size_t geometry_pixels = 0;
  size_t sky_pixels = 0;
  AOMetrics interior;
  AOMetrics silhouette;
  // Over all pixels, sky included; out_of_range counts finite values outside [0, 1].
  size_t nonfinite = 0;  // candidate
  size_t out_of_range = 0;
  size_t reference_nonfinite = 0;
  size_t reference_out_of_range = 0;
};

// 1 where the depth shows geometry, else 0.
std::vector<uint8_t> geometryMask(int width, int height, const std::vector<float>& depth,
                                  const CompareOptions& options = {});

// 1 on silhouette pixels (a subset of the geometry mask), else 0.
std::vector<uint8_t> silhouetteMask(int width, int height, const std::vector<float>& depth,
                                    const CompareOptions& options = {});

// Throws ssao::Error when a vector's size is not width * height or the size is not positive.
Comparison compareAO(int width, int height, const std::vector<float>& candidate,
                     const std::vector<float>& reference, const std::vector<float>& depth,
                     const CompareOptions& options = {});

// Candidate - reference per pixel, 0 on the sky; non-finite where either value is.
std::vector<float> aoDifference(int width, int height, const std::vector<float>& candidate,
                                const std::vector<float>& reference,
                                const std::vector<float>& depth,
                                const CompareOptions& options = {});

// The difference saturates at this magnitude in diffColours.
constexpr float kDiffColourRange = 0.25f;

// RGB bytes (3 per pixel) of a difference from aoDifference on a diverging map: white at 0,
// towards pure blue (0, 0, 255) at -kDiffColourRange and beyond (candidate too dark), towards
// pure red (255, 0, 0) at +kDiffColourRange and beyond (candidate too open), linear in between.
// Sky is mid grey (128, 128, 128), a non-finite difference magenta (255, 0, 255).
std::vector<uint8_t> diffColours(int width, int height, const std::vector<float>& difference,
                                 const std::vector<float>& depth,
                                 const CompareOptions& options = {});

// {"width", "height", "geometry_pixels", "sky_pixels", "interior": {...}, "silhouette": {...},
//  "nonfinite", "out_of_range", "reference_nonfinite", "reference_out_of_range"}; each metrics
// object has "pixels", "rmse", "mae", "bias", "mae_occluded", "mae_open", "psnr", "ssim",
// "pixels_occluded", "pixels_open". A metric of an empty set is null, and so is an infinite
// PSNR (JSON has no infinity): "pixels" and "rmse" tell the two apart.
std::string comparisonJson(const Comparison& comparison);

}  // namespace ssao
SSAO_PUBLIC_END
