#pragma once
// One device, one compiled program and one effect (with its buffers) for every frame of a run:
// each frame read, rendered and written with the checks of a single render.
#include <memory>
#include <string>
#include <vector>

#include "options.hpp"
#include "ssao/camera_source.hpp"
#include "ssao/device.hpp"
#include "ssao/effect.hpp"
#include "ssao/exr_io.hpp"
#include "wall_times.hpp"

namespace ssao::cli {

// A frame read and checked, ready to render: what load() gives and render() takes, so that a
// sequence reads the next frame while the device works on this one.
struct LoadedFrame {
  RenderOptions options;  // with this frame's files
  GBuffer gbuffer;
  ResolvedCamera camera;
  bool use_normals = false;
  WallTimes wall;
};

// A frame whose AO is computed, ready to be written.
struct RenderedFrame {
  LoadedFrame loaded;
  std::vector<float> ao;
  std::vector<KernelTiming> timings;
  std::string device_name;
  bool device_timing = false;
  int runs_before = 0;  // effect runs of the process before this frame's
};

struct FrameResult {
  double device_ms = 0.0;  // the kernels' device time of the timed run
  WallTimes wall;          // its phases
};

class FrameRenderer {
 public:
  // Opens the device the options name (platform and device discovery happen here, once).
  explicit FrameRenderer(const RenderOptions& options);

  // Checks the outputs of the frame whose files `frame` names (options.input, output, png,
  // report) and reads its G-buffer and camera; throws ssao::Error naming the file on any
  // failure. Touches nothing of the renderer's: it may run on another thread than render().
  // `wall` holds the phases measured before the call (the device's opening, for the first
  // frame).
  static LoadedFrame load(const RenderOptions& frame, WallTimes wall = {});
  // Renders a loaded frame on the device.
  RenderedFrame compute(LoadedFrame frame);
  // Writes a rendered frame's outputs; on failure none of them is left behind. Touches nothing
  // of the renderer's: it may run on another thread while the next frame is computed.
  static FrameResult write(RenderedFrame& frame);

 private:
  SSAOEffect& effectFor(int width, int height);

  std::unique_ptr<Device> device_;  // null for the C++ reference
  std::unique_ptr<SSAOEffect> effect_;
  int runs_ = 0;  // effect runs so far: the first one of a process pays the driver's start-up
};

}  // namespace ssao::cli
