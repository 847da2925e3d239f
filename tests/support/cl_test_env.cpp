#include "cl_test_env.hpp"

#include <cstdlib>
#include <cstring>
#include <glm/glm.hpp>

namespace ssao::testing {

Device& testDevice() {
  // Never destroyed: OpenCL runtimes (Oclgrind among them) may tear themselves down before
  // static destructors run, and releasing a context after that corrupts their heap.
  static Device* device = [] {
    const char* selector = std::getenv("SSAO_DEVICE");
    return new Device(selector ? selector : "");
  }();
  return *device;
}

namespace {
constexpr unsigned char kCanary = 0xA5;
}

template <typename T>
GuardedBuffer<T>::GuardedBuffer(Device& device, size_t count, const T* init)
    : device_(device), count_(count) {
  // Sub-buffer origins must be aligned to CL_DEVICE_MEM_BASE_ADDR_ALIGN (in bits).
  const size_t align = device.state().device().getInfo<CL_DEVICE_MEM_BASE_ADDR_ALIGN>() / 8;
  guard_bytes_ = std::max<size_t>(align, 4096);
  const size_t inner_bytes = count * sizeof(T);
  std::vector<unsigned char> host(guard_bytes_ * 2 + inner_bytes, kCanary);
  if (init) std::memcpy(host.data() + guard_bytes_, init, inner_bytes);
  outer_ = cl::Buffer(device.state().context(), CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR,
                      host.size(), host.data());
  cl_buffer_region region{guard_bytes_, inner_bytes};
  inner_ = outer_.createSubBuffer(CL_MEM_READ_WRITE, CL_BUFFER_CREATE_TYPE_REGION, &region);
}

template <typename T>
std::vector<T> GuardedBuffer<T>::read() {
  std::vector<T> out(count_);
  device_.state().queue().enqueueReadBuffer(inner_, CL_TRUE, 0, count_ * sizeof(T), out.data());
  return out;
}

template <typename T>
bool GuardedBuffer<T>::intact() {
  std::vector<unsigned char> host(guard_bytes_ * 2 + count_ * sizeof(T));
  device_.state().queue().enqueueReadBuffer(outer_, CL_TRUE, 0, host.size(), host.data());
  for (size_t i = 0; i < guard_bytes_; ++i)
    if (host[i] != kCanary || host[host.size() - 1 - i] != kCanary) return false;
  return true;
}

template class GuardedBuffer<float>;
template class GuardedBuffer<int>;

}  // namespace ssao::testing
