#pragma once
// The launcher of the kernels in cl/ on caller-owned buffers: any pass, from its descriptor
// (frame/passes.hpp). The OpenCL backend runs the frame's passes with it; the kernel tests run
// them one by one against the C++ reference. Both take the passes from the planner's functions
// (frame/plan.hpp), valid by then: the launcher asserts that the buffers fit the descriptor,
// and throws where an optional image, its buffer and its parameter flag disagree.
// Normals travel between kernels as planes (all x, then all y, then all z): on CPUs the
// work-item loop then loads and stores whole vectors instead of gathering float4s.
#include <CL/opencl.hpp>
#include <map>
#include <string>
#include <vector>

#include "frame/passes.hpp"
#include "opencl/device_state.hpp"

namespace ssao {

std::vector<float> planarNormals(const glm::vec3* normals, size_t count);
std::vector<glm::vec3> interleavedNormals(const std::vector<float>& planar);

class Kernels {
 public:
  explicit Kernels(Device& device);

  // Enqueues `op` on `images`, the buffers of its descriptor's images in that order: null for
  // an optional image that is Image::None in `op`, and only for one. Returns the event of the
  // enqueue (for profiling); does not wait.
  cl::Event run(const Operation& op, const std::vector<const cl::Buffer*>& images);

 private:
  template <typename Op>
  cl::Event enqueue(const Op& op, const std::vector<const cl::Buffer*>& images);
  // The kernel `name` built with `defines` (plus EXACT_WIDTH when the launch grid's rows are
  // whole work-groups), created once and reused.
  cl::Kernel& kernel(const KernelName& name, std::string defines, int launch_width);
  cl::Event launch(cl::Kernel& kernel, const LaunchGrid& grid);
  // A read-only table, uploaded again only when its contents change.
  template <typename T>
  const cl::Buffer& table(const std::string& slot, const std::vector<T>& values);

  DeviceState& device_;
  std::map<std::string, cl::Kernel> kernels_;
  cl::Buffer dummy_image_;  // bound for an absent optional image, which the kernel does not read
  struct Table {
    std::vector<char> bytes;
    cl::Buffer buffer;
  };
  std::map<std::string, Table> tables_;
};

}  // namespace ssao
