#include "sweep_configs.hpp"

#include <cctype>

namespace ssao::bench {
namespace {

SweepConfig makeConfig(const Method& method, int quality, int half, int optimized, int blur) {
  SweepConfig c;
  c.vars.r_ssao_method = method.id;
  c.vars.r_gtao_quality = quality;
  c.vars.r_half_scale_ssao = half;
  c.vars.r_optimized_ssao = optimized;
  c.settings = *method.settings;
  c.settings.BlurPassCount = blur;
  c.method = methodLabel(method, quality);
  c.name =
      c.method + (half ? "+half" : "") + (optimized ? "+opt" : "") + "/b" + std::to_string(blur);
  return c;
}

SweepConfig rayGridConfig(int rays, int steps) {
  const Method& m = defaultMethod();
  SweepConfig c = makeConfig(m, ConfigVars{}.r_gtao_quality, 0, 0, m.settings->BlurPassCount);
  c.ray_grid = true;
  if (rays == m.rays.ray_count && steps == m.rays.step_count) return c;  // the method's own
  c.vars.r_ssao_ray_count = rays;
  c.vars.r_ssao_step_count = steps;
  c.name = c.method + "-r" + std::to_string(rays) + "s" + std::to_string(steps) + "/b" +
           std::to_string(c.settings.BlurPassCount);
  return c;
}

// The default method with `near` near steps a ray instead of its own (r_ssao_near_step_count:
// -1 none).
SweepConfig nearStepConfig(int near) {
  const Method& m = defaultMethod();
  SweepConfig c = makeConfig(m, ConfigVars{}.r_gtao_quality, 0, 0, m.settings->BlurPassCount);
  c.vars.r_ssao_near_step_count = near;
  c.name = c.method + "-n" + std::to_string(near < 0 ? 0 : near) + "/b" +
           std::to_string(c.settings.BlurPassCount);
  return c;
}

// The qualities a method runs at: SSM_GTAO's r_gtao_quality levels, one for the others.
std::vector<int> qualities(const Method& method) {
  if (method.algorithm != Algorithm::Horizon) return {ConfigVars{}.r_gtao_quality};
  std::vector<int> q;
  for (int i = 0; i < kGtaoQualityCount; ++i) q.push_back(i);
  return q;
}

std::string presetName(const Method& method, int quality) {
  std::string name = method.name;
  for (char& ch : name) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (name == "DEFAULT") name = "Default";
  if (method.algorithm == Algorithm::Horizon)
    name += std::string(" ") + kGtaoQualities[quality].name;
  return name;
}

void markPresets(std::vector<SweepConfig>& configs) {
  for (SweepConfig& c : configs) {
    const Method& m = methodFor(c.vars.r_ssao_method);
    const bool own_blur = c.settings.BlurPassCount == m.settings->BlurPassCount;
    const bool own_counts = c.vars.r_ssao_ray_count == 0 && c.vars.r_ssao_step_count == 0 &&
                            c.vars.r_ssao_near_step_count == 0;
    if (!own_blur || !own_counts) continue;
    const bool is_default = &m == &defaultMethod();
    if (!c.vars.r_half_scale_ssao && !c.vars.r_optimized_ssao)
      c.preset = presetName(m, c.vars.r_gtao_quality);
    else if (is_default && c.vars.r_half_scale_ssao != c.vars.r_optimized_ssao)
      c.preset = c.vars.r_half_scale_ssao ? "half" : "optimized";
  }
}

}  // namespace

const Method& defaultMethod() {
  return methodFor(ConfigVars{}.r_ssao_method);
}

std::string methodLabel(const Method& method, int gtao_quality) {
  if (method.algorithm != Algorithm::Horizon) return method.name;
  return std::string(method.name) + "-" + kGtaoQualities[gtao_quality].name;
}

int SweepConfig::gathers_per_pixel() const {
  const Method& m = methodFor(vars.r_ssao_method);
  if (m.algorithm == Algorithm::Horizon) {
    const HorizonSearch h = horizonSearchFor(vars);
    return 2 * h.slice_count * h.step_count;  // both sides of each slice
  }
  const RayMarch r = rayMarchFor(vars);
  return r.ray_count * (r.step_count + r.near_step_count);
}

std::vector<SweepConfig> sweepConfigs(bool quick) {
  std::vector<SweepConfig> configs;
  const Method& def = defaultMethod();
  if (quick) {
    for (const Method& m : methods()) {
      const int q = ConfigVars{}.r_gtao_quality;  // GTAO at its default quality only
      configs.push_back(makeConfig(m, q, 0, 0, m.settings->BlurPassCount));
      configs.back().ray_grid = &m == &def;  // the default method's own counts
    }
    const int blur = def.settings->BlurPassCount;
    configs.push_back(makeConfig(def, ConfigVars{}.r_gtao_quality, 1, 0, blur));
    configs.push_back(makeConfig(def, ConfigVars{}.r_gtao_quality, 0, 1, blur));
    configs.push_back(rayGridConfig(4, 4));
    configs.push_back(rayGridConfig(16, 8));
  } else {
    for (const Method& m : methods())
      for (int q : qualities(m))
        for (int half : {0, 1})
          for (int optimized : {0, 1})
            for (int blur : {0, 1, 2}) {
              SweepConfig c = makeConfig(m, q, half, optimized, blur);
              c.ray_grid = &m == &def && !half && !optimized && blur == m.settings->BlurPassCount;
              configs.push_back(c);
            }
    for (int rays : {4, 8, 16})
      for (int steps : {4, 6, 8})
        if (rays != def.rays.ray_count || steps != def.rays.step_count)
          configs.push_back(rayGridConfig(rays, steps));
    for (int near : {-1, 1, 2, 3})
      if (near != def.rays.near_step_count) configs.push_back(nearStepConfig(near));
  }
  markPresets(configs);
  return configs;
}

}  // namespace ssao::bench
