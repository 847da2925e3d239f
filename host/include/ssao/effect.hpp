#pragma once
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "ssao/camera.hpp"
#include "ssao/device.hpp"
#include "ssao/gbuffer.hpp"
#include "ssao/method.hpp"
#include "ssao/pass_args.hpp"
#include "ssao/settings.hpp"
#include "ssao/vars.hpp"

namespace ssao {

// One frame's inputs. Depth is planar view depth in world units; a pixel whose depth is not
// finite, <= 0 or >= sky_depth is sky (AO exactly 1). Normals are optional; unusable ones
// (zero, NaN) are reconstructed from depth.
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
};

struct KernelTiming {
  std::string name;
  double device_ms;
};

// What one frame runs, decided from the frame, the settings and the config variables.
struct FramePlan {
  bool off = false;           // r_ssao_quality = 0: AO = 1, nothing runs
  bool double_depth = false;  // r_double_depth_ssao: blurred terrain under the rest
  bool half = false;          // r_half_scale_ssao: the SSAO passes at ceil(w/2) x ceil(h/2)
  ScreenArgs full, work;      // work = full, or its half-resolution screen
  NormalArgs normals;
  RaycastArgs raycast;
  bool detail = false;  // SSM_HQ with DetailPathEnable
  DetailArgs detail_args;
};

// The SSAO effect for one resolution. It owns its intermediate buffers and reuses them across
// frames. Per frame, RenderSSAOEffect: [double-depth combine] -> [half-scale downsample] ->
// normals -> ray casting (+ detail path) -> brightness/contrast; BlurSSAO: depth-aware
// separable blur -> [depth-aware upsample]; then ao().
class SSAOEffect {
 public:
  virtual ~SSAOEffect() = default;

  virtual void RenderSSAOEffect(const FrameInput& frame, const SSAOSettings& settings,
                                const ConfigVars& vars) = 0;
  virtual void BlurSSAO(const SSAOSettings& settings) = 0;

  virtual std::vector<float> ao() = 0;  // 1 = open, row 0 = top
  // Device time of each kernel enqueued since the last RenderSSAOEffect started.
  virtual std::vector<KernelTiming> timings() = 0;
  virtual std::string deviceName() const = 0;

  int width() const { return width_; }
  int height() const { return height_; }

 protected:
  SSAOEffect(int width, int height);
  // Checks the frame, settings and variables against this effect before any work is done, and
  // returns what the frame runs. Throws ssao::Error.
  FramePlan planFrame(const FrameInput& frame, const SSAOSettings& settings,
                      const ConfigVars& vars) const;
  int width_, height_;
};

constexpr int kMaxImageSide = 16384;

std::unique_ptr<SSAOEffect> makeOpenCLEffect(Device& device, int width, int height);
// The same effect computed by the scalar C++ reference (no OpenCL needed).
std::unique_ptr<SSAOEffect> makeReferenceEffect(int width, int height);

// The rotation that takes the frame's normals into view space.
glm::mat3 normalsToView(const FrameInput& frame);

}  // namespace ssao
