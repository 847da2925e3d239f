#include "opencl/kernels.hpp"

#include <cassert>
#include <cstring>
#include <string>

#include "frame/passes.hpp"
#include "ssao/error.hpp"

namespace ssao {
namespace {

size_t roundUp(int n, size_t to) {
  return (static_cast<size_t>(n) + to - 1) / to * to;
}

// A descriptor's image as the kernel's argument: its buffer, or the dummy for an absent
// optional image.
const cl::Buffer& bound(const ImageUse&, const cl::Buffer* buffer, const cl::Buffer&) {
  assert(buffer);
  return *buffer;
}
const cl::Buffer& bound(const OptionalImageUse& use, const cl::Buffer* buffer,
                        const cl::Buffer& dummy) {
  if ((use.image == Image::None) != !buffer)
    throw Error(std::string("an optional image is ") + (buffer ? "absent" : "bound") +
                " in the pass but its buffer is " + (buffer ? "given" : "missing"));
  return buffer ? *buffer : dummy;
}

}  // namespace

Kernels::Kernels(Device& device)
    : device_(device.state()),
      dummy_image_(device_.context(), CL_MEM_READ_ONLY, 3 * sizeof(float)) {}

cl::Event Kernels::run(const Operation& op, const std::vector<const cl::Buffer*>& images) {
  return std::visit([&](const auto& o) { return enqueue(o, images); }, op);
}

template <typename Op>
cl::Event Kernels::enqueue(const Op& op, const std::vector<const cl::Buffer*>& images) {
  using Info = PassInfo<Op>;
  const auto uses = Info::images(op);
  assert(images.size() == std::tuple_size_v<decltype(uses)>);
  const LaunchGrid grid = Info::grid(op);
  const std::string defines = Info::defines(op);
  cl::Kernel& k = kernel(Info::kernel, defines, grid.width);
  // The images are the first arguments: image i is argument i.
  cl_uint arg = 0;
  const auto set = [&](const auto& value) { k.setArg(arg++, value); };
  std::apply([&](const auto&... use) { (set(bound(use, images[arg], dummy_image_)), ...); }, uses);
  set(op.params);
  if constexpr (HasTables<Op>::value) {
    // A slot per variant: two passes of one kernel (the first look's ray casting and the full
    // one) keep their own tables, uploaded once.
    const auto slot = [&] {
      return std::string(Info::kernel.entry) + defines + "/" + std::to_string(arg);
    };
    std::apply([&](const auto&... values) { (set(table(slot(), values)), ...); },
               Info::tableArguments(op));
  }
  return launch(k, grid);
}

cl::Kernel& Kernels::kernel(const KernelName& name, std::string defines, int launch_width) {
  // Rows of whole work-groups need no clamp of the column: the EXACT_WIDTH variant's loads
  // stay affine in the work-item id (see cl/screen.h).
  if (launch_width % device_.tuning().local_x == 0) defines += " -D EXACT_WIDTH";
  // A work-group within one tile (cl/tiles.h).
  if (SSAO_TILE_WIDTH % device_.tuning().local_x == 0 &&
      SSAO_TILE_HEIGHT % device_.tuning().local_y == 0)
    defines += " -D SSAO_GROUP_IN_TILE";
  const std::string key = std::string(name.file) + "|" + name.entry + "|" + defines;
  auto it = kernels_.find(key);
  if (it == kernels_.end())
    it = kernels_.emplace(key, cl::Kernel(device_.program(name.file, defines), name.entry)).first;
  return it->second;
}

// Every kernel with the device's work-group shape (device_tuning.cpp); the global size is
// rounded up to it, and kernels guard x < w, y < h.
cl::Event Kernels::launch(cl::Kernel& kernel, const LaunchGrid& grid) {
  const size_t lx = device_.tuning().local_x, ly = device_.tuning().local_y;
  cl::Event event;
  device_.queue().enqueueNDRangeKernel(
      kernel, cl::NullRange, cl::NDRange(roundUp(grid.width, lx), roundUp(grid.height, ly)),
      cl::NDRange(lx, ly), nullptr, &event);
  return event;
}

template <typename T>
const cl::Buffer& Kernels::table(const std::string& slot, const std::vector<T>& values) {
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

}  // namespace ssao
