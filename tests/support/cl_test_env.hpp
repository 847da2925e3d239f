#pragma once
#include <CL/opencl.hpp>
#include <vector>

#include "opencl/device_state.hpp"

namespace ssao::testing {

// The OpenCL device the kernel tests run on: SSAO_DEVICE if set, else the default choice
// (PoCL on a CPU-only machine). One per process: programs are built once.
Device& testDevice();

// A device buffer with guard bands: `count` elements of T in the middle of a larger buffer
// whose margins hold a canary pattern. The kernels see a sub-buffer of exactly `count`
// elements; intact() checks no write landed outside it.
template <typename T>
class GuardedBuffer {
 public:
  GuardedBuffer(Device& device, size_t count, const T* init = nullptr);
  cl::Buffer& buffer() { return inner_; }
  std::vector<T> read();
  bool intact();

 private:
  Device& device_;
  size_t count_, guard_bytes_;
  cl::Buffer outer_, inner_;
};

}  // namespace ssao::testing
