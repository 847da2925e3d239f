// Noise against ray count, before the blur: the per-pixel noise of one frame is measured as the
// difference of two runs that differ only in their seed (sigma = rms(AO_1 - AO_2) / sqrt 2),
// on the partly occluded floor and wall of the crease (truth 0.2..0.95, interior), for ray
// counts 2..64 (r_ssao_ray_count; r_optimized_ssao halves them) and, for SSM_GTAO, its
// qualities (1, 2, 3, 9 slices). The figure is the slope of log sigma against log rays (or
// slices): -0.5 is 1/sqrt(rays), steeper is the stratified spiral doing better than random.
// On the C++ reference, which shares the kernels' sampling (cl/rotation.h, the spiral) line for
// line: OpenCL builds a program per ray count, some 20 s each on PoCL, too slow for CI.
#include <cmath>

#include "pixels.hpp"

namespace ssao::stability {
namespace {

double sigma(Context& context, const Frame& f, const Mode& mode, const Mask& region,
             const std::function<void(ConfigVars&)>& vars) {
  RunOptions options;
  options.settings = [](SSAOSettings& s) { s.BlurPassCount = 0; };
  options.vars = vars;
  options.reference = true;
  options.seed = 1;
  const std::vector<float> a = context.run(f, mode, options);
  options.seed = 2;
  const std::vector<float> b = context.run(f, mode, options);
  return std::sqrt(meanOver(region, [&](size_t i) { return (a[i] - b[i]) * (a[i] - b[i]); }) / 2);
}

// Least-squares slope of log y against log x.
double logSlope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

double noiseSlope(Context& context, const Mode& mode) {
  const Frame& f = sceneFrame(context, "crease", 320, 180, 64);
  const Mask region = where(
      interiorMask(f), [&](size_t i) { return f.render.ao[i] > 0.2f && f.render.ao[i] < 0.95f; });
  std::vector<double> counts, sigmas;
  if (methodFor(mode.vars.r_ssao_method).algorithm == Algorithm::Horizon) {
    for (int q = 0; q < kGtaoQualityCount; ++q) {
      counts.push_back(kGtaoQualities[q].slice_count);
      sigmas.push_back(
          sigma(context, f, mode, region, [=](ConfigVars& v) { v.r_gtao_quality = q; }));
    }
  } else {
    for (int rays : {2, 4, 8, 16, 32, 64}) {
      counts.push_back(mode.vars.r_optimized_ssao ? rays / 2 : rays);
      sigmas.push_back(
          sigma(context, f, mode, region, [=](ConfigVars& v) { v.r_ssao_ray_count = rays; }));
    }
  }
  return logSlope(counts, sigmas);
}

}  // namespace

// Measured: -0.73 for the ray casting (-0.71 at half scale), -0.62 with the optimized tile,
// -0.97 for SSM_GTAO's slices. A noise that fell only as 1/sqrt(rays) (-0.5) fails all of them
// but the optimized one's, which is held a little steeper than that.
std::vector<Case> noiseCases() {
  return {{SSAO_STABILITY_GROUP,
           "crease, noise before the blur against rays (slices for SSM_GTAO)",
           "d log σ / d log rays",
           Bound::AtMost,
           {{"SSM_DEFAULT", -0.62},
            {"SSM_HQ", -0.62},
            {"SSM_GTAO", -0.85},
            {"half scale", -0.6},
            {"optimized", -0.53}},
           noiseSlope,
           "the noise falls faster than 1/√rays: the stratified spiral of directions beats "
           "independent rays"}};
}

}  // namespace ssao::stability
