#include "sweep_output.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ssao/error.hpp"

namespace ssao::bench {
namespace {

using nlohmann::ordered_json;

// JSON has no NaN: null instead.
ordered_json number(double v) {
  return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
}

std::ofstream open(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw Error("cannot write " + path.string());
  return out;
}

// The variables and settings a configuration varies.
ordered_json varied(const SweepConfig& c) {
  return {{"r_ssao_method", c.vars.r_ssao_method},
          {"r_gtao_quality", c.vars.r_gtao_quality},
          {"r_half_scale_ssao", c.vars.r_half_scale_ssao},
          {"r_optimized_ssao", c.vars.r_optimized_ssao},
          {"r_ssao_ray_count", c.vars.r_ssao_ray_count},
          {"r_ssao_step_count", c.vars.r_ssao_step_count},
          {"r_ssao_near_step_count", c.vars.r_ssao_near_step_count},
          {"BlurPassCount", c.settings.BlurPassCount}};
}

ordered_json series(const std::vector<ScalingSeries>& all) {
  ordered_json j = ordered_json::array();
  for (const ScalingSeries& s : all)
    j.push_back({{"name", s.name},
                 {"x", s.x},
                 {"ms", s.ms},
                 {"exponent", s.fit.exponent},
                 {"prefactor", s.fit.prefactor}});
  return j;
}

}  // namespace

void writeCsv(const SweepResult& r, const std::filesystem::path& path) {
  std::ofstream out = open(path);
  const auto passes = r.passNames();
  out << "name,method";
  const ordered_json columns = varied(SweepConfig{});
  for (const auto& item : columns.items()) out << "," << item.key();
  out << ",ray_count,step_count,near_step_count,total_ms,total_min_ms,total_max_ms,roofline_"
         "fraction,mean_rmse,"
         "mean_mae_open,pareto";
  for (const std::string& p : passes)
    out << "," << p << "_ms," << p << "_min_ms," << p << "_max_ms";
  for (const std::string& s : r.scenes) out << ",rmse_" << s;
  out << "\n";
  char buf[64];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return std::string(buf);
  };
  for (const ConfigResult& c : r.configs) {
    const RayMarch rays = rayMarchFor(c.config.vars);
    out << c.config.name << "," << c.config.method;
    const ordered_json values = varied(c.config);
    for (const auto& item : values.items()) out << "," << item.value();
    out << "," << rays.ray_count << "," << rays.step_count << "," << rays.near_step_count << ","
        << num(c.total_ms) << "," << num(c.total_min_ms) << "," << num(c.total_max_ms) << ","
        << num(c.bound_ms / c.total_ms) << "," << num(c.accuracy.mean_rmse) << ","
        << num(c.accuracy.mean_mae_open) << "," << (c.pareto ? 1 : 0);
    for (const std::string& name : passes) {
      PassTime t;
      for (const PassTime& p : c.passes)
        if (p.name == name) t = p;
      out << "," << num(t.median_ms) << "," << num(t.min_ms) << "," << num(t.max_ms);
    }
    for (double v : c.accuracy.rmse) out << "," << num(v);
    out << "\n";
  }
}

void writeJson(const SweepResult& r, const std::filesystem::path& path) {
  ordered_json j;
  j["device"] = r.device;
  j["date"] = r.date;
  j["quick"] = r.quick;
  j["timing"] = {{"width", r.width},
                 {"height", r.height},
                 {"warmup", r.warmup},
                 {"repeat", r.repeat},
                 {"source", "OpenCL profiling events; median, min, max over the timed frames"},
                 {"frame", "the bench's analytic scene (bench/bench_frame.cpp)"}};
  j["accuracy"] = {
      {"width", r.accuracy_width},
      {"height", r.accuracy_height},
      {"spp", r.spp},
      {"scenes", r.scenes},
      {"settings", "neutralSSAOSettings(ao_distance), the configuration's BlurPassCount"},
      {"metrics", "compareAO interior: RMSE, MAE_open; means over the scenes"},
      {"no_ao_mean_rmse", number(r.no_ao.mean_rmse)},
      {"no_ao_mean_mae_open", number(r.no_ao.mean_mae_open)}};
  j["roofline"] = {{"bandwidth_gbps", r.roofline.bandwidth_gbps},
                   {"gather_rate_gps", r.roofline.gather_rate_gps},
                   {"gather_pattern_rays", r.roofline.gather_rays},
                   {"gather_pattern_steps", r.roofline.gather_steps}};
  j["reference"] = ordered_json::array();
  for (const ReferenceTime& t : r.reference)
    j["reference"].push_back({{"preset", t.preset},
                              {"width", t.width},
                              {"height", t.height},
                              {"ms", t.ms},
                              {"scaled_ms", t.scaled_ms},
                              {"ratio_to_opencl", t.ratio},
                              {"source", "host wall clock, one run, scaled by pixel count"}});
  j["scaling"] = {{"pixels", series(r.pixel_scaling)}, {"rays_x_steps", series(r.ray_scaling)}};
  j["pareto_front"] = ordered_json::array();
  for (const ConfigResult* c : paretoFront(r.configs)) j["pareto_front"].push_back(c->config.name);
  j["configurations"] = ordered_json::array();
  for (const ConfigResult& c : r.configs) {
    const RayMarch rays = rayMarchFor(c.config.vars);
    ordered_json cj = {{"name", c.config.name},
                       {"method", c.config.method},
                       {"preset", c.config.preset},
                       {"vars", varied(c.config)},
                       {"ray_count", rays.ray_count},
                       {"step_count", rays.step_count},
                       {"near_step_count", rays.near_step_count},
                       {"total_ms", c.total_ms},
                       {"total_min_ms", c.total_min_ms},
                       {"total_max_ms", c.total_max_ms},
                       {"bound_ms", c.bound_ms},
                       {"roofline_fraction", c.bound_ms / c.total_ms},
                       {"mean_rmse", number(c.accuracy.mean_rmse)},
                       {"mean_mae_open", number(c.accuracy.mean_mae_open)},
                       {"pareto", c.pareto}};
    cj["passes"] = ordered_json::array();
    for (const PassTime& p : c.passes)
      cj["passes"].push_back({{"name", p.name},
                              {"median_ms", p.median_ms},
                              {"min_ms", p.min_ms},
                              {"max_ms", p.max_ms},
                              {"bound", p.bound.kind},
                              {"bound_ms", p.bound.ms},
                              {"roofline_fraction", p.bound.ms / p.median_ms}});
    for (size_t i = 0; i < r.scenes.size() && i < c.accuracy.rmse.size(); ++i) {
      cj["rmse"][r.scenes[i]] = number(c.accuracy.rmse[i]);
      cj["mae_open"][r.scenes[i]] = number(c.accuracy.mae_open[i]);
    }
    j["configurations"].push_back(cj);
  }
  std::ofstream out = open(path);
  out << j.dump(2) << "\n";
}

}  // namespace ssao::bench
