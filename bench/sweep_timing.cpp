#include "sweep_timing.hpp"

#include <algorithm>

namespace ssao::bench {

ConfigResult timeConfig(SSAOEffect& effect, const BenchFrame& frame, const SweepConfig& config,
                        int warmup, int repeat, const Roofline& roofline) {
  const FrameSamples s =
      timeEffect(effect, frame.input(), config.settings, config.vars, warmup, repeat);
  ConfigResult r;
  r.config = config;
  const std::map<std::string, PassBound> bounds = passBounds(frame.input(), config, roofline);
  for (const std::string& name : s.pass_order) {
    const std::vector<double>& v = s.passes.at(name);
    const auto bound = bounds.find(name);
    PassTime t{name, median(v), *std::min_element(v.begin(), v.end()),
               *std::max_element(v.begin(), v.end()),
               bound == bounds.end() ? PassBound{} : bound->second};
    r.bound_ms += t.bound.ms;
    r.passes.push_back(t);
  }
  r.total_ms = median(s.totals);
  r.total_min_ms = *std::min_element(s.totals.begin(), s.totals.end());
  r.total_max_ms = *std::max_element(s.totals.begin(), s.totals.end());
  return r;
}

}  // namespace ssao::bench
