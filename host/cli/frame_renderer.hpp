#pragma once
// One device, one compiled program and one effect (with its buffers) for every frame of a run:
// each frame read, rendered and written with the checks of a single render.
#include <memory>
#include <string>
#include <vector>

#include "options.hpp"
#include "ssao/device.hpp"
#include "ssao/effect.hpp"
#include "wall_times.hpp"

namespace ssao::cli {

struct FrameResult {
  double device_ms = 0.0;  // the kernels' device time of the timed run
  WallTimes wall;          // its phases
};

class FrameRenderer {
 public:
  // Opens the device the options name (platform and device discovery happen here, once).
  explicit FrameRenderer(const RenderOptions& options);

  // Renders the frame whose files `frame` names (options.input, output, png, report) and
  // writes its outputs; throws ssao::Error naming the file on any failure, leaving none of
  // that frame's outputs behind. `wall` holds the phases measured before the call (the
  // device's opening, for the first frame).
  FrameResult render(const RenderOptions& frame, WallTimes wall = {});

 private:
  SSAOEffect& effectFor(int width, int height);

  std::unique_ptr<Device> device_;  // null for the C++ reference
  std::unique_ptr<SSAOEffect> effect_;
  int runs_ = 0;  // effect runs so far: the first one of a process pays the driver's start-up
};

}  // namespace ssao::cli
