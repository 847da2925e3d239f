// Resolution independence: contact at 640 x 360 and at 1920 x 1080 should agree region by
// region. The image is cut into 16 x 9 blocks; in each block that is geometry (not sky, not
// within 2 px of a silhouette) over 90 % of its pixels at both sizes, the mean AO of the two
// sizes; the figure is the largest difference over the blocks.
#include <algorithm>
#include <cmath>

#include "pixels.hpp"

namespace ssao::stability {
namespace {

constexpr int kBlocksX = 16, kBlocksY = 9;

struct BlockMeans {
  std::vector<double> mean;
  std::vector<bool> usable;
};

BlockMeans blockMeans(const Frame& f, const std::vector<float>& ao) {
  const Mask interior = interiorMask(f);
  const int w = f.render.width, h = f.render.height;
  std::vector<double> sum(kBlocksX * kBlocksY, 0.0);
  std::vector<size_t> n(sum.size(), 0), all(sum.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t b = static_cast<size_t>(y * kBlocksY / h) * kBlocksX + x * kBlocksX / w;
      const size_t i = static_cast<size_t>(y) * w + x;
      ++all[b];
      if (interior[i]) sum[b] += ao[i], ++n[b];
    }
  BlockMeans m;
  for (size_t b = 0; b < sum.size(); ++b) {
    m.usable.push_back(n[b] >= 0.9 * all[b]);
    m.mean.push_back(n[b] ? sum[b] / n[b] : 0.0);
  }
  return m;
}

double largestBlockDifference(Context& context, const Mode& mode) {
  // The ground truth is not compared here: one sample per pixel is enough for the G-buffer.
  const Frame& low = sceneFrame(context, "contact", 640, 360, 1);
  const Frame& high = sceneFrame(context, "contact", 1920, 1080, 1);
  const BlockMeans a = blockMeans(low, context.run(low, mode));
  const BlockMeans b = blockMeans(high, context.run(high, mode));
  double worst = 0.0;
  for (size_t i = 0; i < a.mean.size(); ++i)
    if (a.usable[i] && b.usable[i]) worst = std::max(worst, std::abs(a.mean[i] - b.mean[i]));
  return worst;
}

}  // namespace

// Measured: 0.008-0.011 (the blur's taps are pixels, so it covers a third of the area at
// 1920 x 1080; without it 0.010).
std::vector<Case> resolutionCases() {
  return {{SSAO_STABILITY_GROUP, "contact, 640 × 360 against 1920 × 1080",
           "largest |Δ mean AO| over 16 × 9 blocks", Bound::AtMost,
           everyMode(0.012, 0.014, 0.012, 0.012, 0.011, 0.013), largestBlockDifference,
           "the same scene at 640 × 360 and at 1920 × 1080 agrees block by block within about "
           "0.01"}};
}

}  // namespace ssao::stability
