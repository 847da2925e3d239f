#include "opencl/kernels.hpp"

#include <cassert>
#include <cstdio>
#include <cstring>
#include <string>

#include "frame/passes.hpp"

namespace ssao {
namespace {

size_t roundUp(int n, size_t to) {
  return (static_cast<size_t>(n) + to - 1) / to * to;
}

template <typename... Args>
void setArgs(cl::Kernel& k, const Args&... args) {
  cl_uint i = 0;
  (k.setArg(i++, args), ...);
}

std::string define(const char* name, int value) {
  return std::string(" -D ") + name + "=" + std::to_string(value);
}

// A list of floats as a build option, each an exact hexadecimal literal: the kernel declares
// it as a program-scope constant array, which the compiler folds into the unrolled loops.
std::string defineFloats(const char* name, const std::vector<float>& values) {
  std::string list;
  char literal[32];
  for (const float v : values) {
    std::snprintf(literal, sizeof literal, "%s%af", list.empty() ? "" : ",", v);
    list += literal;
  }
  return std::string(" -D ") + name + "=" + list;
}

// The build options of the ray casting's compile-time fields, and its direction set.
std::string raycastDefines(const RaycastParams& p, const std::vector<glm::vec4>& ray_directions) {
  assert(ray_directions.size() == static_cast<size_t>(p.ray_count));
  std::vector<float> directions;
  for (const glm::vec4& d : ray_directions) directions.insert(directions.end(), {d.x, d.y, d.z});
  return define("RAY_COUNT", p.ray_count) + define("STEP_COUNT", p.step_count) +
         (p.tiled ? " -D TILED_RANDOMIZATION" : "") + defineFloats("RAY_DIRECTIONS", directions);
}

}  // namespace

Kernels::Kernels(Device& device)
    : device_(device.state()),
      dummy_normals_(device_.context(), CL_MEM_READ_ONLY, 3 * sizeof(float)) {}

cl::Kernel& Kernels::kernel(const KernelName& name, std::string defines, int launch_width) {
  // Rows of whole work-groups need no clamp of the column: the EXACT_WIDTH variant's loads
  // stay affine in the work-item id (see cl/screen.h).
  if (launch_width % device_.tuning().local_x == 0) defines += " -D EXACT_WIDTH";
  const std::string key = std::string(name.file) + "|" + name.entry + "|" + defines;
  auto it = kernels_.find(key);
  if (it == kernels_.end())
    it = kernels_.emplace(key, cl::Kernel(device_.program(name.file, defines), name.entry)).first;
  return it->second;
}

// Every kernel with the device's work-group shape (device_tuning.cpp); the global size is
// rounded up to it, and kernels guard x < w, y < h.
cl::Event Kernels::launch(cl::Kernel& kernel, int width, int height) {
  const size_t lx = device_.tuning().local_x, ly = device_.tuning().local_y;
  cl::Event event;
  device_.queue().enqueueNDRangeKernel(kernel, cl::NullRange,
                                       cl::NDRange(roundUp(width, lx), roundUp(height, ly)),
                                       cl::NDRange(lx, ly), nullptr, &event);
  return event;
}

template <typename T>
const cl::Buffer& Kernels::table(const char* slot, const std::vector<T>& values) {
  Table& t = tables_[slot];
  const size_t bytes = values.size() * sizeof(T);
  if (t.bytes.size() != bytes || std::memcmp(t.bytes.data(), values.data(), bytes) != 0) {
    t.bytes.assign(reinterpret_cast<const char*>(values.data()),
                   reinterpret_cast<const char*>(values.data()) + bytes);
    t.buffer = cl::Buffer(device_.context(), CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, bytes,
                          t.bytes.data());
  }
  return t.buffer;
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

cl::Event Kernels::normals(const NormalsParams& p, const cl::Buffer& depth,
                           const cl::Buffer* normals_in, cl::Buffer& out) {
  NormalsParams args = p;
  args.has_input = p.has_input && normals_in;
  cl::Kernel& k =
      kernel(PassInfo<NormalsOp>::kernel, args.has_input ? " -D HAS_INPUT" : "", p.screen.width);
  setArgs(k, depth, args.has_input ? *normals_in : dummy_normals_, out, args);
  return launch(k, p.screen.width, p.screen.height);
}

cl::Event Kernels::raycast(const RaycastParams& p, const RaycastTables& tables,
                           const cl::Buffer& depth, const cl::Buffer& normals, cl::Buffer& ao) {
  assert(tables.tone.size() == static_cast<size_t>(p.ray_count) + 1);
  // Ray and step counts are compile-time constants so the loops unroll; each variant is built
  // once per process and cached on disk.
  cl::Kernel& k =
      kernel(PassInfo<RaycastOp>::kernel, raycastDefines(p, tables.directions), p.screen.width);
  setArgs(k, depth, normals, table("tone", tables.tone), ao, p);
  return launch(k, p.screen.width, p.screen.height);
}

cl::Event Kernels::gtao(const GtaoParams& p, const GtaoTables& tables, const cl::Buffer& depth,
                        const cl::Buffer& normals, cl::Buffer& ao) {
  assert(tables.rotations.size() == 2 * static_cast<size_t>(p.slice_count));
  assert(tables.tone.size() == static_cast<size_t>(kGtaoToneSteps) + 1);
  const std::string defines = define("SLICE_COUNT", p.slice_count) +
                              define("STEP_COUNT", p.step_count) +
                              (p.tiled ? " -D TILED_RANDOMIZATION" : "") +
                              defineFloats("SLICE_ROTATIONS", tables.rotations);
  cl::Kernel& k = kernel(PassInfo<GtaoOp>::kernel, defines, p.screen.width);
  setArgs(k, depth, normals, table("gtao_tone", tables.tone), ao, p);
  return launch(k, p.screen.width, p.screen.height);
}

cl::Event Kernels::detail(const DetailParams& p, const DetailTables& tables,
                          const cl::Buffer& depth, const cl::Buffer& normals, cl::Buffer& ao) {
  const RaycastParams& r = p.rays;
  cl::Kernel& k = kernel(PassInfo<DetailOp>::kernel,
                         " -D DETAIL_PATH" + raycastDefines(r, tables.directions), r.screen.width);
  setArgs(k, depth, normals, ao, p);
  return launch(k, r.screen.width, r.screen.height);
}

cl::Event Kernels::blur(const BlurParams& p, const cl::Buffer& ao_in, const cl::Buffer& depth,
                        cl::Buffer& ao_out) {
  assert(p.taps >= 1 && p.taps <= SSAO_MAX_BLUR_TAPS);
  // The tap count is a compile-time constant so the loop unrolls (one variant per count).
  cl::Kernel& k =
      kernel(PassInfo<BlurOp>::kernel,
             define("TAPS", p.taps) + (p.horizontal ? " -D HORIZONTAL" : ""), p.screen.width);
  setArgs(k, ao_in, depth, ao_out, p);
  return launch(k, p.screen.width, p.screen.height);
}

cl::Event Kernels::downsample(const ResampleParams& p, const cl::Buffer& depth,
                              const cl::Buffer* normals, cl::Buffer& half_depth,
                              cl::Buffer& half_normals) {
  ResampleParams args = p;
  args.has_normals = p.has_normals && normals;
  const std::string defines = std::string(args.has_normals ? " -D HAS_NORMALS" : "") +
                              (p.full.width % 2 ? " -D ODD_WIDTH" : "");
  cl::Kernel& k = kernel(PassInfo<DownsampleOp>::kernel, defines, p.half_width);
  setArgs(k, depth, args.has_normals ? *normals : dummy_normals_, half_depth, half_normals, args);
  return launch(k, p.half_width, p.half_height);
}

cl::Event Kernels::upsample(const ResampleParams& p, const cl::Buffer& half_ao,
                            const cl::Buffer& half_depth, const cl::Buffer& depth, cl::Buffer& ao) {
  cl::Kernel& k = kernel(PassInfo<UpsampleOp>::kernel, "", p.full.width);
  setArgs(k, half_ao, half_depth, depth, ao, p);
  return launch(k, p.full.width, p.full.height);
}

cl::Event Kernels::linearizeDepth(const LinearizeDepthParams& p, const cl::Buffer& raw,
                                  cl::Buffer& depth) {
  cl::Kernel& k = kernel(PassInfo<LinearizeDepthOp>::kernel, "", p.screen.width);
  setArgs(k, raw, depth, p);
  return launch(k, p.screen.width, p.screen.height);
}

cl::Event Kernels::terrainDownsample(const ResampleParams& p, const cl::Buffer& terrain,
                                     cl::Buffer& half_terrain) {
  cl::Kernel& k = kernel(PassInfo<TerrainDownsampleOp>::kernel, "", p.half_width);
  setArgs(k, terrain, half_terrain, p);
  return launch(k, p.half_width, p.half_height);
}

cl::Event Kernels::terrainBlur(const TerrainBlurParams& p, const cl::Buffer& in, cl::Buffer& out) {
  cl::Kernel& k = kernel(PassInfo<TerrainBlurOp>::kernel, define("TAPS", p.taps), p.screen.width);
  setArgs(k, in, out, p);
  return launch(k, p.screen.width, p.screen.height);
}

cl::Event Kernels::terrainAoDown(const TerrainAoParams& p, const cl::Buffer& depth,
                                 const cl::Buffer& terrain, const cl::Buffer& ao,
                                 cl::Buffer& half_geometry, cl::Buffer& half_ao) {
  cl::Kernel& k = kernel(PassInfo<TerrainAoDownOp>::kernel, "", p.half_width);
  setArgs(k, depth, terrain, ao, half_geometry, half_ao, p);
  return launch(k, p.half_width, p.half_height);
}

cl::Event Kernels::terrainAoBlur(const TerrainAoParams& p, const cl::Buffer& geometry,
                                 const cl::Buffer& ao_in, const cl::Buffer& ao_base,
                                 cl::Buffer& out) {
  cl::Kernel& k =
      kernel(PassInfo<TerrainAoBlurOp>::kernel, p.horizontal ? "-D HORIZONTAL" : "", p.half_width);
  setArgs(k, geometry, ao_in, ao_base, out, p);
  return launch(k, p.half_width, p.half_height);
}

cl::Event Kernels::terrainAoUp(const TerrainAoParams& p, const cl::Buffer& depth,
                               const cl::Buffer& terrain, const cl::Buffer& half_change,
                               const cl::Buffer& ao_in, cl::Buffer& ao_out) {
  cl::Kernel& k = kernel(PassInfo<TerrainAoUpOp>::kernel, "", p.full.width);
  setArgs(k, depth, terrain, half_change, ao_in, ao_out, p);
  return launch(k, p.full.width, p.full.height);
}

cl::Event Kernels::combineTerrain(const CombineTerrainParams& p, const cl::Buffer& depth,
                                  const cl::Buffer& terrain, const cl::Buffer& terrain_smooth,
                                  cl::Buffer& combined, cl::Buffer* normals) {
  CombineTerrainParams args = p;
  args.has_normals = p.has_normals && normals;
  cl::Kernel& k = kernel(PassInfo<CombineTerrainOp>::kernel, "", p.screen.width);
  setArgs(k, depth, terrain, terrain_smooth, combined, normals ? *normals : dummy_normals_, args);
  return launch(k, p.screen.width, p.screen.height);
}

}  // namespace ssao
