#pragma once
// Typed launchers of the kernels in cl/, one per kernel, on caller-owned buffers, each taking
// the kernel's parameter struct (cl/params.h) and, where the kernel reads any, its tables
// (frame/params.hpp). The OpenCL backend runs the frame's passes with them; the kernel tests call
// them one by one against the C++ reference. Both come from the planner's functions
// (frame/plan.hpp) and are valid by then: the launchers only assert that the tables fit. Each
// returns the event of its enqueue (for profiling); none waits.
// Normals travel between kernels as planes (all x, then all y, then all z): on CPUs the
// work-item loop then loads and stores whole vectors instead of gathering float4s.
#include <CL/opencl.hpp>
#include <map>
#include <string>
#include <vector>

#include "frame/params.hpp"
#include "opencl/device_state.hpp"

namespace ssao {

struct KernelName;

std::vector<float> planarNormals(const glm::vec3* normals, size_t count);
std::vector<glm::vec3> interleavedNormals(const std::vector<float>& planar);

class Kernels {
 public:
  explicit Kernels(Device& device);

  // Hardware depth (float[w*h]) -> planar view depth.
  cl::Event linearizeDepth(const LinearizeDepthParams& p, const cl::Buffer& raw, cl::Buffer& depth);
  // depth: float[w*h]; normals_in: planar float[3*w*h] or null; out: planar float[3*w*h].
  cl::Event normals(const NormalsParams& p, const cl::Buffer& depth, const cl::Buffer* normals_in,
                    cl::Buffer& out);
  // normals: planar, from normals(); ao: float[w*h].
  cl::Event raycast(const RaycastParams& p, const RaycastTables& tables, const cl::Buffer& depth,
                    const cl::Buffer& normals, cl::Buffer& ao);
  // normals: planar, from normals(); ao: float[w*h].
  cl::Event gtao(const GtaoParams& p, const GtaoTables& tables, const cl::Buffer& depth,
                 const cl::Buffer& normals, cl::Buffer& ao);
  // ao (float[w*h]) is multiplied in place by the detail shadowing.
  cl::Event detail(const DetailParams& p, const DetailTables& tables, const cl::Buffer& depth,
                   const cl::Buffer& normals, cl::Buffer& ao);
  // One 1-D pass; ao_in and ao_out must differ.
  cl::Event blur(const BlurParams& p, const cl::Buffer& ao_in, const cl::Buffer& depth,
                 cl::Buffer& ao_out);
  // Full depth (+ planar normals or null) -> half depth and planar half normals.
  cl::Event downsample(const ResampleParams& p, const cl::Buffer& depth, const cl::Buffer* normals,
                       cl::Buffer& half_depth, cl::Buffer& half_normals);
  // Half AO + half depth + full depth -> full AO.
  cl::Event upsample(const ResampleParams& p, const cl::Buffer& half_ao,
                     const cl::Buffer& half_depth, const cl::Buffer& depth, cl::Buffer& ao);
  // The terrain at half resolution, every other pixel of every other row.
  cl::Event terrainDownsample(const ResampleParams& p, const cl::Buffer& terrain,
                              cl::Buffer& half_terrain);
  // One 1-D pass of the terrain blur; in and out must differ.
  cl::Event terrainBlur(const TerrainBlurParams& p, const cl::Buffer& in, cl::Buffer& out);
  // The AO blur along the terrain (terrain_ao.cl): its half-resolution images, one 1-D pass
  // (out differs from the inputs; the vertical pass writes the change from ao_base), and the
  // change added to the full-resolution AO (ao_out differs from ao_in).
  cl::Event terrainAoDown(const TerrainAoParams& p, const cl::Buffer& depth,
                          const cl::Buffer& terrain, const cl::Buffer& ao,
                          cl::Buffer& half_geometry, cl::Buffer& half_ao);
  cl::Event terrainAoBlur(const TerrainAoParams& p, const cl::Buffer& geometry,
                          const cl::Buffer& ao_in, const cl::Buffer& ao_base, cl::Buffer& out);
  cl::Event terrainAoUp(const TerrainAoParams& p, const cl::Buffer& depth,
                        const cl::Buffer& terrain, const cl::Buffer& half_change,
                        const cl::Buffer& ao_in, cl::Buffer& ao_out);
  // combined = terrain_smooth (half resolution, interpolated) where the pixel shows the
  // terrain, else depth; normals (planar,
  // may be null) are set to NaN on the terrain pixels the blur moved.
  cl::Event combineTerrain(const CombineTerrainParams& p, const cl::Buffer& depth,
                           const cl::Buffer& terrain, const cl::Buffer& terrain_smooth,
                           cl::Buffer& combined, cl::Buffer* normals);

 private:
  // The kernel `name` (a pass descriptor's, frame/passes.hpp) built with `defines` (plus
  // EXACT_WIDTH when the launch screen's rows are whole work-groups), created once and reused.
  cl::Kernel& kernel(const KernelName& name, std::string defines, int launch_width);
  cl::Event launch(cl::Kernel& kernel, int width, int height);
  // A read-only table, uploaded again only when its contents change.
  template <typename T>
  const cl::Buffer& table(const char* slot, const std::vector<T>& values);

  DeviceState& device_;
  std::map<std::string, cl::Kernel> kernels_;
  cl::Buffer dummy_normals_;  // bound when there are no input normals
  struct Table {
    std::vector<char> bytes;
    cl::Buffer buffer;
  };
  std::map<std::string, Table> tables_;
};

}  // namespace ssao
