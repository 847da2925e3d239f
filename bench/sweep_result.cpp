#include "sweep_result.hpp"

#include <algorithm>
#include <cmath>

namespace ssao::bench {

double ConfigResult::passMs(const std::string& pass) const {
  for (const PassTime& p : passes)
    if (p.name == pass) return p.median_ms;
  return 0.0;
}

std::vector<std::string> SweepResult::passNames() const {
  std::vector<std::string> names;
  for (const ConfigResult& c : configs)
    for (const PassTime& p : c.passes)
      if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
  return names;
}

PowerLaw fitPowerLaw(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = std::min(x.size(), y.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < n; ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  PowerLaw p;
  const double var = n * sxx - sx * sx;
  if (n < 2 || var <= 0) return p;
  p.exponent = (n * sxy - sx * sy) / var;
  p.prefactor = std::exp((sy - p.exponent * sx) / n);
  return p;
}

void markParetoFront(std::vector<ConfigResult>& configs) {
  for (ConfigResult& c : configs) {
    c.pareto = true;
    for (const ConfigResult& o : configs) {
      const bool no_worse =
          o.total_ms <= c.total_ms && o.accuracy.mean_rmse <= c.accuracy.mean_rmse;
      const bool better = o.total_ms < c.total_ms || o.accuracy.mean_rmse < c.accuracy.mean_rmse;
      if (&o != &c && no_worse && better) c.pareto = false;
    }
  }
}

std::vector<const ConfigResult*> paretoFront(const std::vector<ConfigResult>& configs) {
  std::vector<const ConfigResult*> front;
  for (const ConfigResult& c : configs)
    if (c.pareto) front.push_back(&c);
  std::sort(front.begin(), front.end(),
            [](const ConfigResult* a, const ConfigResult* b) { return a->total_ms < b->total_ms; });
  return front;
}

}  // namespace ssao::bench
