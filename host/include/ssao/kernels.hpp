#pragma once
#include <CL/opencl.hpp>
#include <map>
#include <string>
#include <vector>

#include "ssao/device.hpp"
#include "ssao/pass_args.hpp"

namespace ssao {

// Typed launchers of the kernels in cl/, one per kernel, on caller-owned buffers. The effect
// chains them; the kernel tests call them one by one against the C++ reference. Each returns
// the event of its enqueue (for profiling); none waits.
// Normals travel between kernels as planes (all x, then all y, then all z): on CPUs the
// work-item loop then loads and stores whole vectors instead of gathering float4s.
std::vector<float> planarNormals(const glm::vec3* normals, size_t count);
std::vector<glm::vec3> interleavedNormals(const std::vector<float>& planar);

class Kernels {
 public:
  explicit Kernels(Device& device);

  // depth: float[w*h]; normals_in: planar float[3*w*h] (see planarNormals) or null;
  // out: planar float[3*w*h].
  cl::Event normals(const ScreenArgs& screen, const NormalArgs& args, const cl::Buffer& depth,
                    const cl::Buffer* normals_in, cl::Buffer& out);

  // normals: planar float[3*w*h] from normals(); out: float[w*h]. The direction, rotation and tone
  // tables (method.hpp) are uploaded here, a few hundred bytes per call.
  cl::Event raycast(const ScreenArgs& screen, const RaycastArgs& args, const cl::Buffer& depth,
                    const cl::Buffer& normals, cl::Buffer& ao_out);

  // The detail path: ao (float[w*h]) is multiplied in place by the detail shadowing.
  cl::Event detail(const ScreenArgs& screen, const DetailArgs& args, const cl::Buffer& depth,
                   const cl::Buffer& normals, cl::Buffer& ao);

  // r_half_scale_ssao. downsample: full depth (+ planar normals or null) -> half depth and
  // planar half normals. upsample: half AO + half depth + full depth -> full AO.
  cl::Event downsample(const ScreenArgs& full, const cl::Buffer& depth, const cl::Buffer* normals,
                       cl::Buffer& half_depth, cl::Buffer& half_normals);
  cl::Event upsample(const ScreenArgs& full, const cl::Buffer& half_ao,
                     const cl::Buffer& half_depth, const cl::Buffer& depth, cl::Buffer& ao);

  // r_double_depth_ssao: one 1-D pass of the terrain blur (in != out), spanning `radius` world
  // units at each pixel's depth.
  cl::Event terrainBlurPass(const ScreenArgs& screen, float radius, int step_x, int step_y,
                            const cl::Buffer& in, cl::Buffer& out);

  // r_double_depth_ssao: combined = terrain_smooth where the pixel shows the terrain, else depth;
  // normals (planar, may be null) are set to NaN on terrain pixels.
  cl::Event combineTerrain(const ScreenArgs& screen, const cl::Buffer& depth,
                           const cl::Buffer& terrain, const cl::Buffer& terrain_smooth,
                           cl::Buffer& combined, cl::Buffer* normals);

  // One 1-D pass along (step_x, step_y); ao_in and ao_out must differ.
  cl::Event blurPass(const ScreenArgs& screen, const BlurArgs& args, int step_x, int step_y,
                     const cl::Buffer& ao_in, const cl::Buffer& depth, cl::Buffer& ao_out);

 private:
  cl::Event launch(cl::Kernel& kernel, const ScreenArgs& screen);

  Device& device_;
  // The kernel `name` of cl/<file>.cl built with `defines` (plus EXACT_WIDTH when the launch
  // screen's rows are whole work-groups), created once and reused.
  cl::Kernel& kernel(const std::string& file, const char* name, std::string defines,
                     const ScreenArgs& launch_screen);

  std::map<std::string, cl::Kernel> kernels_;
  cl::Buffer dummy_normals_;  // bound when there are no input normals
  cl::Buffer directions_, detail_directions_, tone_, spatial_;  // tables of the last launches
  cl::Buffer terrain_spatial_;
};

}  // namespace ssao
