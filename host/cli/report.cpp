#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

namespace ssao::cli {

bool isCompleteReport(const std::string& path, ImageSize size) {
  std::ifstream in(path, std::ios::binary);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  const auto holds = [&j](const char* key, int value) {
    return j.contains(key) && j[key].is_number_integer() && j[key].get<long>() == value;
  };
  return j.is_object() && holds("width", size.width) && holds("height", size.height) &&
         j.contains("total_device_ms");
}

std::string reportJson(const RenderRecord& r) {
  nlohmann::ordered_json j;
  j["input"] = r.options.input;
  j["output"] = r.options.output;
  j["width"] = r.gbuffer.width;
  j["height"] = r.gbuffer.height;
  j["device"] = r.device;
  // NaN timings: the driver measured nothing (they are written as null, never as 0).
  const bool measured = std::none_of(r.timings.begin(), r.timings.end(),
                                     [](const KernelTiming& t) { return std::isnan(t.device_ms); });
  j["timing_source"] = !measured         ? "not available: the device measured nothing"
                       : r.device_timing ? "OpenCL profiling events"
                                         : "host wall clock";
  j["camera_source"] = r.camera.source;
  j["camera"] = nlohmann::json::parse(cameraToJson(r.camera.camera));
  j["depth_channel"] = r.gbuffer.depth_channel;
  j["normal_channels"] = r.normals_used ? r.gbuffer.normal_channels : "reconstructed from depth";
  j["preset"] = r.options.preset;
  for (const auto& f : settingsFields(r.options.settings)) j["settings"][f.name] = f.value;
  const ConfigVars vars = resolved(r.options.vars);  // as the frame used them
  for (const auto& v : configVarValues(vars)) j["config_vars"][v.name] = v.value;
  const Method& method = methodFor(vars.r_ssao_method);
  j["method"] = {
      {"r_ssao_method", method.id}, {"name", method.spec_name}, {"summary", method.summary}};
  auto march = [](const RayMarch& m) {
    return nlohmann::ordered_json{{"ray_count", m.ray_count},
                                  {"step_count", m.step_count},
                                  {"thickness_scale", m.thickness_scale},
                                  {"normal_bias", m.normal_bias},
                                  {"depth_epsilon", m.depth_epsilon},
                                  {"tiled", m.tiled},
                                  {"thin_width_scale", m.thin_width_scale},
                                  {"near_step_count", m.near_step_count},
                                  {"near_reach", m.near_reach},
                                  {"first_look", m.first_look}};
  };
  if (method.algorithm == Algorithm::Horizon) {
    const HorizonSearch h = horizonSearchFor(vars);
    j["horizon_search"] = {{"slice_count", h.slice_count},
                           {"step_count", h.step_count},
                           {"falloff", h.falloff},
                           {"thin_occluder", h.thin_occluder},
                           {"depth_epsilon", h.depth_epsilon},
                           {"tiled", vars.r_optimized_ssao != 0}};
  } else {
    j["ray_march"] = march(rayMarchFor(vars));
    if (usesDetailPath(vars, r.options.settings))
      j["detail_ray_march"] = march(detailRayMarchFor(vars));
  }
  j["seed"] = r.options.seed;
  double total = 0.0;
  j["kernels"] = nlohmann::json::array();
  for (const auto& t : r.timings) {
    j["kernels"].push_back({{"name", t.name}, {"device_ms", t.device_ms}});
    total += t.device_ms;
  }
  j["total_device_ms"] = total;
  // A process's first launch of each kernel pays the driver's one-time start-up (PoCL's, above
  // all): those device times are no measure of the steady state, which --warmup gives.
  j["kernel_launch"] =
      r.runs_before == 0 ? "first (includes the driver's start-up; see --warmup)" : "steady state";
  j["effect_runs_before"] = r.runs_before;
  double wall = 0.0;
  j["wall_ms"] = nlohmann::ordered_json::object();
  for (const auto& [phase, ms] : r.wall_ms) {
    j["wall_ms"][phase] = ms;
    wall += ms;
  }
  j["total_wall_ms"] = wall;
  return j.dump(2) + "\n";
}

}  // namespace ssao::cli
