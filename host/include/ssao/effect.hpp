#pragma once
// The SSAO effect of the specification: RenderSSAOEffect, then BlurSSAO, on one frame's
// G-buffer, computed by OpenCL kernels (makeOpenCLEffect) or by their plain C++ reference
// (makeReferenceEffect). Both run the same passes (docs/ARCHITECTURE.md).
#include <CL/cl.h>

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "ssao/camera.hpp"
#include "ssao/export.hpp"
#include "ssao/method.hpp"
#include "ssao/settings.hpp"
#include "ssao/vars.hpp"

SSAO_PUBLIC_BEGIN
namespace ssao {

class Device;

// Sky/background: any depth that is not finite, <= 0, or >= the sky threshold (Cycles writes
// 1e10 for the background, EEVEE 65504: pass a lower threshold for the latter). Sky AO is 1.
constexpr float kDefaultSkyDepth = 1e9f;
bool isSky(float depth, float sky_depth = kDefaultSkyDepth);

// The largest image side the effect, the EXR reader and the scene renderer accept.
constexpr int kMaxImageSide = 16384;

// One frame's inputs. Depth is planar view depth in world units unless depth_encoding says
// otherwise (row 0 = top). Normals are
// optional; unusable ones (zero, NaN) are reconstructed from depth.
struct FrameInput {
  int width = 0;
  int height = 0;
  const float* depth = nullptr;
  const glm::vec3* normals = nullptr;
  const float* terrain_depth = nullptr;  // r_double_depth_ssao: the terrain alone, planar depth
  NormalSpace normal_space = NormalSpace::World;
  Camera camera;
  float sky_depth = kDefaultSkyDepth;
  unsigned int seed = 0;  // of the per-pixel ray rotation: fixed seed, reproducible frames
  // Of `depth` (the terrain depth is planar): hardware depth is linearised on the device with
  // the camera's near and far planes.
  DepthEncoding depth_encoding = DepthEncoding::Linear;
};

// One frame's input and output in buffers of the effect's OpenCL context (renderBuffers).
struct DeviceBuffers {
  cl_mem depth = nullptr;    // float[w*h], as FrameInput::depth
  cl_mem normals = nullptr;  // float[3*w*h], x y z a pixel as FrameInput::normals, or null
  cl_mem ao = nullptr;       // float[w*h], written: the frame's AO, as ao() returns it
};

struct KernelTiming {
  std::string name;  // the pass, e.g. "raycast", "blur_h"
  // OpenCL profiling events; host wall clock for the reference. NaN when the device measured
  // nothing (a queue without profiling, a driver that writes 1 ns or less for every command).
  double device_ms;
};

// The SSAO effect for one resolution. It owns its intermediate buffers and reuses them across
// frames. Per frame: RenderSSAOEffect ([double-depth combine] -> [half-scale downsample] ->
// normals -> ray casting (+ detail path) -> brightness/contrast); BlurSSAO (depth-aware
// separable blur -> [depth-aware upsample]); then ao(). Errors throw ssao::Error.
class SSAOEffect {
 public:
  virtual ~SSAOEffect() = default;

  virtual void RenderSSAOEffect(const FrameInput& frame, const SSAOSettings& settings,
                                const ConfigVars& vars) = 0;
  virtual void BlurSSAO(const SSAOSettings& settings) = 0;
  // RenderSSAOEffect and BlurSSAO on device buffers, the AO written into buffers.ao: every
  // command is enqueued on the device's queue after `wait`, none is waited for, and no data
  // goes through the host. `frame` gives the rest of the frame (its arrays are ignored; a
  // terrain depth is not supported here). Returns the event of the last command, which the
  // caller releases. An effect of makeReferenceEffect throws.
  virtual cl_event renderBuffers(const FrameInput& frame, const DeviceBuffers& buffers,
                                 const SSAOSettings& settings, const ConfigVars& vars,
                                 const std::vector<cl_event>& wait = {}) = 0;

  // 1 = open, row 0 = top. A frame that skipped BlurSSAO still comes back at full resolution.
  virtual std::vector<float> ao() = 0;
  // Each pass run since the last RenderSSAOEffect started, in order.
  virtual std::vector<KernelTiming> timings() = 0;
  virtual std::string deviceName() const = 0;
  virtual bool deviceTiming() const = 0;  // timings from OpenCL profiling events

  virtual int width() const = 0;
  virtual int height() const = 0;
};

// Throws ssao::Error for a size outside 1..kMaxImageSide.
std::unique_ptr<SSAOEffect> makeOpenCLEffect(Device& device, int width, int height);
// The same effect computed by the scalar C++ reference (no OpenCL needed).
std::unique_ptr<SSAOEffect> makeReferenceEffect(int width, int height);

}  // namespace ssao
SSAO_PUBLIC_END
