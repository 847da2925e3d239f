#pragma once
#include <string>
#include <vector>

#include "options.hpp"
#include "ssao/camera_source.hpp"
#include "ssao/effect.hpp"

namespace ssao::cli {

struct RenderRecord {
  const RenderOptions& options;
  const GBuffer& gbuffer;
  const ResolvedCamera& camera;
  bool normals_used;
  std::string device;
  bool device_timing;  // false: host wall-clock (reference path)
  std::vector<KernelTiming> timings;
};

// The --report JSON: settings used, config variables, ray march, device, camera source,
// channels, per-kernel device ms and their sum under "total_device_ms".
std::string reportJson(const RenderRecord& record);

}  // namespace ssao::cli
