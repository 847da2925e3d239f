#pragma once
#include "suite.hpp"

namespace ssao::stability {

// `scene` at 320 x 180 (ground truth 64 spp, its standard error on this mean below 0.001):
// mean (truth - AO) over the open background (truth > 0.98) whose nearest foreground pixel is
// min_px..max_px away. Positive: occlusion leaks onto the background.
double backgroundLeak(Context& context, const Mode& mode, const std::string& scene, int min_px,
                      int max_px, const RunOptions& options = {});

}  // namespace ssao::stability
