#include "sweep_accuracy.hpp"

#include <cmath>
#include <limits>

#include "ssao/compare.hpp"

namespace ssao::bench {
namespace {

void add(Accuracy& a, const TruthFrame& f, const std::vector<float>& ao) {
  const GBuffer& g = f.gbuffer;
  const AOMetrics m = compareAO(g.width, g.height, ao, f.truth, g.depth).interior;
  a.rmse.push_back(m.rmse.value_or(std::numeric_limits<double>::quiet_NaN()));
  a.mae_open.push_back(m.mae_open.value_or(std::numeric_limits<double>::quiet_NaN()));
}

double meanOfFinite(const std::vector<double>& v) {
  double sum = 0.0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) sum += x, ++n;
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

void finish(Accuracy& a) {
  a.mean_rmse = meanOfFinite(a.rmse);
  a.mean_mae_open = meanOfFinite(a.mae_open);
}

}  // namespace

Accuracy measureAccuracy(SSAOEffect& effect, const std::vector<TruthFrame>& frames,
                         const SweepConfig& config) {
  Accuracy a;
  for (const TruthFrame& f : frames) {
    SSAOSettings s = neutralSSAOSettings(f.ao_distance, settingsFor(config.vars));
    s.BlurPassCount = config.settings.BlurPassCount;
    effect.RenderSSAOEffect(f.input(), s, config.vars);
    effect.BlurSSAO(s);
    add(a, f, effect.ao());
  }
  finish(a);
  return a;
}

Accuracy noAoAccuracy(const std::vector<TruthFrame>& frames) {
  Accuracy a;
  for (const TruthFrame& f : frames) add(a, f, std::vector<float>(f.gbuffer.depth.size(), 1.0f));
  finish(a);
  return a;
}

}  // namespace ssao::bench
