#pragma once
// Accuracy of one configuration against the ground truth of every scene: neutral settings
// (Radius = the scene's AO distance) with the configuration's BlurPassCount, via compareAO.
#include <vector>

#include "ground_truth.hpp"
#include "ssao/effect.hpp"
#include "sweep_configs.hpp"

namespace ssao::bench {

struct Accuracy {
  std::vector<double> rmse;      // per scene, interior pixels
  std::vector<double> mae_open;  // per scene; NaN where the scene has no open pixels
  double mean_rmse = 0.0;
  double mean_mae_open = 0.0;  // over the scenes that have open pixels
};

// `effect` has the frames' size.
Accuracy measureAccuracy(SSAOEffect& effect, const std::vector<TruthFrame>& frames,
                         const SweepConfig& config);
// The same for "no AO" (1 everywhere).
Accuracy noAoAccuracy(const std::vector<TruthFrame>& frames);

}  // namespace ssao::bench
