#include "ssao/compare.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "ssao/error.hpp"

namespace ssao {
namespace {

bool showsGeometry(float depth, float sky_depth) {
  return !isSky(depth, sky_depth);
}

void checkSize(int width, int height, const std::vector<float>& values, const char* what) {
  if (width <= 0 || height <= 0)
    throw Error("compare: image size " + std::to_string(width) + "x" + std::to_string(height) +
                " is not positive");
  if (values.size() != size_t(width) * size_t(height))
    throw Error(std::string("compare: ") + what + " has " + std::to_string(values.size()) +
                " values for a " + std::to_string(width) + "x" + std::to_string(height) + " image");
}

// One separable pass of the normalised, truncated Gaussian: along x when dx == 1, along y
// otherwise. The weights of the taps inside the image are renormalised to sum to 1, which for a
// separable kernel gives the same result as renormalising the cut 2-D window.
std::vector<double> gaussianPass(int width, int height, const std::vector<double>& in,
                                 const std::vector<double>& taps, bool along_x) {
  std::vector<double> out(in.size());
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double sum = 0.0;
      double weight = 0.0;
      for (int k = -kSsimRadius; k <= kSsimRadius; ++k) {
        const int sx = along_x ? x + k : x;
        const int sy = along_x ? y : y + k;
        if (sx < 0 || sx >= width || sy < 0 || sy >= height) continue;
        const double w = taps[size_t(k + kSsimRadius)];
        sum += w * in[size_t(sy) * size_t(width) + size_t(sx)];
        weight += w;
      }
      out[size_t(y) * size_t(width) + size_t(x)] = sum / weight;
    }
  }
  return out;
}

std::vector<double> gaussianBlur(int width, int height, const std::vector<double>& in) {
  std::vector<double> taps(2 * kSsimRadius + 1);
  for (int k = -kSsimRadius; k <= kSsimRadius; ++k)
    taps[size_t(k + kSsimRadius)] = std::exp(-0.5 * k * k / (kSsimSigma * kSsimSigma));
  return gaussianPass(width, height, gaussianPass(width, height, in, taps, true), taps, false);
}

// The SSIM of the window centred on each pixel (see compare.hpp for how sky and non-finite
// values are filled in).
std::vector<double> ssimMap(int width, int height, const std::vector<float>& candidate,
                            const std::vector<float>& reference,
                            const std::vector<uint8_t>& geometry) {
  const size_t n = candidate.size();
  std::vector<double> x(n), y(n), xx(n), yy(n), xy(n);
  for (size_t i = 0; i < n; ++i) {
    double a = 1.0;
    double b = 1.0;
    if (geometry[i]) {
      const bool a_ok = std::isfinite(candidate[i]);
      const bool b_ok = std::isfinite(reference[i]);
      a = a_ok ? candidate[i] : (b_ok ? reference[i] : 1.0);
      b = b_ok ? reference[i] : (a_ok ? candidate[i] : 1.0);
    }
    x[i] = a;
    y[i] = b;
    xx[i] = a * a;
    yy[i] = b * b;
    xy[i] = a * b;
  }
  const std::vector<double> mx = gaussianBlur(width, height, x);
  const std::vector<double> my = gaussianBlur(width, height, y);
  const std::vector<double> mxx = gaussianBlur(width, height, xx);
  const std::vector<double> myy = gaussianBlur(width, height, yy);
  const std::vector<double> mxy = gaussianBlur(width, height, xy);
  std::vector<double> ssim(n);
  for (size_t i = 0; i < n; ++i) {
    const double vx = mxx[i] - mx[i] * mx[i];
    const double vy = myy[i] - my[i] * my[i];
    const double cov = mxy[i] - mx[i] * my[i];
    ssim[i] = ((2.0 * mx[i] * my[i] + kSsimC1) * (2.0 * cov + kSsimC2)) /
              ((mx[i] * mx[i] + my[i] * my[i] + kSsimC1) * (vx + vy + kSsimC2));
  }
  return ssim;
}

struct Sums {
  size_t pixels = 0, occluded = 0, open = 0;
  double sum_e = 0.0, sum_abs = 0.0, sum_sq = 0.0, sum_abs_occluded = 0.0, sum_abs_open = 0.0;
  double sum_ssim = 0.0;

  void add(double cand, double ref, double ssim, const CompareOptions& o) {
    const double e = cand - ref;
    ++pixels;
    sum_e += e;
    sum_abs += std::abs(e);
    sum_sq += e * e;
    sum_ssim += ssim;
    if (ref < o.occluded_below) {
      ++occluded;
      sum_abs_occluded += std::abs(e);
    }
    if (ref > o.open_above) {
      ++open;
      sum_abs_open += std::abs(e);
    }
  }

  AOMetrics metrics() const {
    AOMetrics m;
    m.pixels = pixels;
    m.pixels_occluded = occluded;
    m.pixels_open = open;
    if (pixels > 0) {
      const double count = double(pixels);
      const double mse = sum_sq / count;
      m.rmse = std::sqrt(mse);
      m.mae = sum_abs / count;
      m.bias = sum_e / count;
      m.psnr = mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : HUGE_VAL;
      m.ssim = sum_ssim / count;
    }
    if (occluded > 0) m.mae_occluded = sum_abs_occluded / double(occluded);
    if (open > 0) m.mae_open = sum_abs_open / double(open);
    return m;
  }
};

nlohmann::json optionalJson(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return nullptr;
  return *v;
}

nlohmann::json metricsJson(const AOMetrics& m) {
  return {{"pixels", m.pixels},
          {"rmse", optionalJson(m.rmse)},
          {"mae", optionalJson(m.mae)},
          {"bias", optionalJson(m.bias)},
          {"mae_occluded", optionalJson(m.mae_occluded)},
          {"mae_open", optionalJson(m.mae_open)},
          {"psnr", optionalJson(m.psnr)},
          {"ssim", optionalJson(m.ssim)},
          {"pixels_occluded", m.pixels_occluded},
          {"pixels_open", m.pixels_open}};
}

unsigned char channel(double fraction) {
  return static_cast<unsigned char>(std::lround(255.0 * std::clamp(fraction, 0.0, 1.0)));
}

}  // namespace

std::vector<uint8_t> geometryMask(int width, int height, const std::vector<float>& depth,
                                  const CompareOptions& options) {
  checkSize(width, height, depth, "depth");
  std::vector<uint8_t> mask(depth.size());
  for (size_t i = 0; i < depth.size(); ++i) mask[i] = showsGeometry(depth[i], options.sky_depth);
  return mask;
}

std::vector<uint8_t> silhouetteMask(int width, int height, const std::vector<float>& depth,
                                    const CompareOptions& options) {
  const std::vector<uint8_t> geometry = geometryMask(width, height, depth, options);
  std::vector<uint8_t> mask(depth.size(), 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t c = size_t(y) * size_t(width) + size_t(x);
      if (!geometry[c]) continue;
      const float limit = options.silhouette_jump * depth[c];
      bool edge = false;
      for (int dy = -1; dy <= 1 && !edge; ++dy) {
        for (int dx = -1; dx <= 1 && !edge; ++dx) {
          const int nx = x + dx;
          const int ny = y + dy;
          // The image border is not an edge of the scene.
          if ((dx == 0 && dy == 0) || nx < 0 || nx >= width || ny < 0 || ny >= height) continue;
          const size_t n = size_t(ny) * size_t(width) + size_t(nx);
          edge = !geometry[n] || std::abs(depth[n] - depth[c]) > limit;
        }
      }
      mask[c] = edge;
    }
  }
  return mask;
}

Comparison compareAO(int width, int height, const std::vector<float>& candidate,
                     const std::vector<float>& reference, const std::vector<float>& depth,
                     const CompareOptions& options) {
  checkSize(width, height, candidate, "candidate");
  checkSize(width, height, reference, "reference");
  checkSize(width, height, depth, "depth");
  const std::vector<uint8_t> geometry = geometryMask(width, height, depth, options);
  const std::vector<uint8_t> silhouette = silhouetteMask(width, height, depth, options);
  const std::vector<double> ssim = ssimMap(width, height, candidate, reference, geometry);

  Comparison result;
  result.width = width;
  result.height = height;
  Sums interior, edges;
  for (size_t i = 0; i < candidate.size(); ++i) {
    const float c = candidate[i];
    const float r = reference[i];
    const bool c_ok = std::isfinite(c);
    const bool r_ok = std::isfinite(r);
    result.nonfinite += !c_ok;
    result.out_of_range += c_ok && (c < 0.0f || c > 1.0f);
    result.reference_nonfinite += !r_ok;
    result.reference_out_of_range += r_ok && (r < 0.0f || r > 1.0f);
    if (!geometry[i]) {
      ++result.sky_pixels;
      continue;
    }
    ++result.geometry_pixels;
    if (!c_ok || !r_ok) continue;
    (silhouette[i] ? edges : interior).add(c, r, ssim[i], options);
  }
  result.interior = interior.metrics();
  result.silhouette = edges.metrics();
  return result;
}

std::vector<float> aoDifference(int width, int height, const std::vector<float>& candidate,
                                const std::vector<float>& reference,
                                const std::vector<float>& depth, const CompareOptions& options) {
  checkSize(width, height, candidate, "candidate");
  checkSize(width, height, reference, "reference");
  const std::vector<uint8_t> geometry = geometryMask(width, height, depth, options);
  std::vector<float> difference(candidate.size(), 0.0f);
  for (size_t i = 0; i < candidate.size(); ++i)
    if (geometry[i]) difference[i] = candidate[i] - reference[i];
  return difference;
}

std::vector<uint8_t> diffColours(int width, int height, const std::vector<float>& difference,
                                 const std::vector<float>& depth, const CompareOptions& options) {
  checkSize(width, height, difference, "difference");
  const std::vector<uint8_t> geometry = geometryMask(width, height, depth, options);
  std::vector<uint8_t> rgb(difference.size() * 3);
  for (size_t i = 0; i < difference.size(); ++i) {
    uint8_t* p = &rgb[i * 3];
    if (!geometry[i]) {
      p[0] = p[1] = p[2] = 128;
    } else if (!std::isfinite(difference[i])) {
      p[0] = 255;
      p[1] = 0;
      p[2] = 255;
    } else {
      const double t = std::clamp(double(difference[i]) / kDiffColourRange, -1.0, 1.0);
      p[0] = t < 0.0 ? channel(1.0 + t) : 255;
      p[1] = channel(1.0 - std::abs(t));
      p[2] = t > 0.0 ? channel(1.0 - t) : 255;
    }
  }
  return rgb;
}

std::string comparisonJson(const Comparison& c) {
  const nlohmann::json j = {{"width", c.width},
                            {"height", c.height},
                            {"geometry_pixels", c.geometry_pixels},
                            {"sky_pixels", c.sky_pixels},
                            {"interior", metricsJson(c.interior)},
                            {"silhouette", metricsJson(c.silhouette)},
                            {"nonfinite", c.nonfinite},
                            {"out_of_range", c.out_of_range},
                            {"reference_nonfinite", c.reference_nonfinite},
                            {"reference_out_of_range", c.reference_out_of_range}};
  return j.dump();
}

}  // namespace ssao
