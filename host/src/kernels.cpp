#include "ssao/kernels.hpp"

#include <string>

#include "ssao/error.hpp"

namespace ssao {
namespace {

// One fixed local size: PoCL compiles a work-group function per distinct size, and GPUs are
// happy with 64-lane groups. The global size is rounded up; kernels guard x < w, y < h.
constexpr size_t kLocalX = 64, kLocalY = 4;

size_t roundUp(int n, size_t to) {
  return (static_cast<size_t>(n) + to - 1) / to * to;
}

cl_float4 row(const glm::mat3& m, int r) {
  return {{m[0][r], m[1][r], m[2][r], 0.0f}};
}

template <typename... Args>
void setArgs(cl::Kernel& k, const Args&... args) {
  cl_uint i = 0;
  (k.setArg(i++, args), ...);
}

template <typename T>
cl::Buffer constantBuffer(Device& device, const std::vector<T>& data) {
  return cl::Buffer(device.context(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR,
                    data.size() * sizeof(T), const_cast<T*>(data.data()));
}

}  // namespace

Kernels::Kernels(Device& device)
    : device_(device),
      dummy_normals_(device.context(), CL_MEM_READ_ONLY, 3 * sizeof(float)),
      terrain_spatial_(constantBuffer(device, blurSpatialWeights(kTerrainBlurTaps))) {}

cl::Kernel& Kernels::kernel(const std::string& file, const char* name, std::string defines,
                            const ScreenArgs& launch_screen) {
  // Rows of whole work-groups need no clamp of the column: the EXACT_WIDTH variant's loads
  // stay affine in the work-item id (see cl/screen.h).
  if (launch_screen.width % kLocalX == 0) defines += " -D EXACT_WIDTH";
  const std::string key = file + "|" + name + "|" + defines;
  auto it = kernels_.find(key);
  if (it == kernels_.end())
    it = kernels_.emplace(key, cl::Kernel(device_.program(file, defines), name)).first;
  return it->second;
}

cl::Event Kernels::launch(cl::Kernel& kernel, const ScreenArgs& s) {
  cl::Event event;
  device_.queue().enqueueNDRangeKernel(
      kernel, cl::NullRange, cl::NDRange(roundUp(s.width, kLocalX), roundUp(s.height, kLocalY)),
      cl::NDRange(kLocalX, kLocalY), nullptr, &event);
  return event;
}

std::vector<float> planarNormals(const glm::vec3* normals, size_t count) {
  std::vector<float> planar(3 * count);
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < 3; ++c) planar[c * count + i] = normals[i][c];
  return planar;
}

std::vector<glm::vec3> interleavedNormals(const std::vector<float>& planar) {
  const size_t count = planar.size() / 3;
  std::vector<glm::vec3> normals(count);
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < 3; ++c) normals[i][c] = planar[c * count + i];
  return normals;
}

cl::Event Kernels::normals(const ScreenArgs& s, const NormalArgs& a, const cl::Buffer& depth,
                           const cl::Buffer* normals_in, cl::Buffer& out) {
  const bool has_input = a.has_input && normals_in;
  cl::Kernel& k = kernel("normals", "ssao_normals", "", s);
  setArgs(k, depth, has_input ? *normals_in : dummy_normals_, out, s.width, s.height, s.scale.x,
          s.scale.y, cl_int(s.ortho), s.sky_depth, cl_int(has_input), row(a.to_view, 0),
          row(a.to_view, 1), row(a.to_view, 2));
  return launch(k, s);
}

cl::Event Kernels::raycast(const ScreenArgs& s, const RaycastArgs& a, const cl::Buffer& depth,
                           const cl::Buffer& normals, cl::Buffer& ao_out) {
  validate(a.march);
  // Ray and step counts are compile-time constants so the loops unroll; each variant is built
  // once per process and cached on disk.
  const std::string defines = "-D RAY_COUNT=" + std::to_string(a.march.ray_count) +
                              " -D STEP_COUNT=" + std::to_string(a.march.step_count) +
                              (a.march.tiled ? " -D TILED_RANDOMIZATION" : "");
  cl::Kernel& k = kernel("raycast", "ssao_raycast", defines, s);
  directions_ = constantBuffer(device_, cosineDirections(a.march.ray_count));
  tone_ = constantBuffer(device_, toneTable(a.march.ray_count, a.brightness, a.contrast));
  setArgs(k, depth, normals, directions_, tone_, ao_out, s.width, s.height, s.scale.x, s.scale.y,
          cl_int(s.ortho), s.sky_depth, a.radius, a.depth_range, a.expand_start, a.expand_coef,
          a.march.thickness_scale, a.march.normal_bias, a.march.depth_epsilon, cl_uint(a.seed));
  return launch(k, s);
}

cl::Event Kernels::detail(const ScreenArgs& s, const DetailArgs& a, const cl::Buffer& depth,
                          const cl::Buffer& normals, cl::Buffer& ao) {
  const RaycastArgs& r = a.rays;
  validate(r.march);
  const std::string defines = "-D DETAIL_PATH -D RAY_COUNT=" + std::to_string(r.march.ray_count) +
                              " -D STEP_COUNT=" + std::to_string(r.march.step_count);
  cl::Kernel& k = kernel("raycast", "ssao_detail", defines, s);
  detail_directions_ = constantBuffer(device_, cosineDirections(r.march.ray_count));
  setArgs(k, depth, normals, detail_directions_, ao, s.width, s.height, s.scale.x, s.scale.y,
          cl_int(s.ortho), s.sky_depth, r.radius, r.depth_range, r.expand_start, r.expand_coef,
          r.march.thickness_scale, r.march.normal_bias, r.march.depth_epsilon, cl_uint(r.seed),
          a.strength, a.fade_out);
  return launch(k, s);
}

cl::Event Kernels::downsample(const ScreenArgs& full, const cl::Buffer& depth,
                              const cl::Buffer* normals, cl::Buffer& half_depth,
                              cl::Buffer& half_normals) {
  const ScreenArgs half = halfScreen(full);
  cl::Kernel& k = kernel("resample", "ssao_downsample", "", half);
  setArgs(k, depth, normals ? *normals : dummy_normals_, half_depth, half_normals, full.width,
          full.height, half.width, half.height, full.sky_depth, cl_int(normals != nullptr));
  return launch(k, half);
}

cl::Event Kernels::upsample(const ScreenArgs& full, const cl::Buffer& half_ao,
                            const cl::Buffer& half_depth, const cl::Buffer& depth, cl::Buffer& ao) {
  const ScreenArgs half = halfScreen(full);
  cl::Kernel& k = kernel("resample", "ssao_upsample", "", full);
  setArgs(k, half_ao, half_depth, depth, ao, full.width, full.height, half.width, half.height,
          full.sky_depth, kUpsampleDepthTolerance);
  return launch(k, full);
}

cl::Event Kernels::terrainBlurPass(const ScreenArgs& s, float radius, int step_x, int step_y,
                                   const cl::Buffer& in, cl::Buffer& out) {
  cl::Kernel& k =
      kernel("terrain", "ssao_terrain_blur", "-D TAPS=" + std::to_string(kTerrainBlurTaps), s);
  setArgs(k, in, terrain_spatial_, out, s.width, s.height, s.scale.x, cl_int(s.ortho), s.sky_depth,
          cl_int(step_x), cl_int(step_y), radius, kTerrainBlurSensitivity);
  return launch(k, s);
}

cl::Event Kernels::combineTerrain(const ScreenArgs& s, const cl::Buffer& depth,
                                  const cl::Buffer& terrain, const cl::Buffer& terrain_smooth,
                                  cl::Buffer& combined, cl::Buffer* normals) {
  cl::Kernel& k = kernel("terrain", "ssao_combine_terrain", "", s);
  setArgs(k, depth, terrain, terrain_smooth, combined, normals ? *normals : dummy_normals_, s.width,
          s.height, s.sky_depth, kTerrainEpsilon, cl_int(normals != nullptr));
  return launch(k, s);
}

cl::Event Kernels::blurPass(const ScreenArgs& s, const BlurArgs& a, int step_x, int step_y,
                            const cl::Buffer& ao_in, const cl::Buffer& depth, cl::Buffer& ao_out) {
  if (a.taps < 1 || a.taps > kMaxBlurTapCount)
    throw Error("blur: taps must be in [1, " + std::to_string(kMaxBlurTapCount) + "]");
  // The tap count is a compile-time constant so the loop unrolls (one variant per count).
  cl::Kernel& k = kernel("blur", "ssao_blur", "-D TAPS=" + std::to_string(a.taps), s);
  spatial_ = constantBuffer(device_, blurSpatialWeights(a.taps));
  setArgs(k, ao_in, depth, spatial_, ao_out, s.width, s.height, s.sky_depth, cl_int(step_x),
          cl_int(step_y), a.strength, a.depth_sensitivity);
  return launch(k, s);
}

}  // namespace ssao
