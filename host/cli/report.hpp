#pragma once
#include <string>
#include <utility>
#include <vector>

#include "options.hpp"
#include "ssao/camera_source.hpp"
#include "ssao/effect.hpp"
#include "ssao/exr_io.hpp"

namespace ssao::cli {

struct RenderRecord {
  const RenderOptions& options;
  const GBuffer& gbuffer;
  const ResolvedCamera& camera;
  bool normals_used;
  std::string device;
  bool device_timing;  // false: host wall-clock (reference path)
  std::vector<KernelTiming> timings;
  int runs_before;  // effect runs of this process before the timed one (warm-up, earlier frames)
  std::vector<std::pair<std::string, double>> wall_ms;  // the phases until the report's writing
};

// The --report JSON: settings used, config variables, ray march, device, camera source,
// channels, per-kernel device ms and their sum under "total_device_ms", whether those are a
// first launch or steady state, and the wall-clock ms of each phase.
std::string reportJson(const RenderRecord& record);

// True when `path` holds a whole report of an image of that size (for --skip-existing).
bool isCompleteReport(const std::string& path, ImageSize size);

}  // namespace ssao::cli
