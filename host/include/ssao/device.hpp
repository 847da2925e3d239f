#pragma once
#include <CL/cl.h>

#include <memory>
#include <string>
#include <vector>

#include "ssao/export.hpp"

namespace ssao {
class DeviceState;  // the library's own (host/src/opencl/device_state.hpp)
}

SSAO_PUBLIC_BEGIN
namespace ssao {

// One OpenCL device as `ssao devices` lists it, with the capabilities the effect relies on.
struct DeviceInfo {
  std::string platform;
  std::string name;
  std::string type;            // "GPU", "CPU", ...
  std::string version;         // CL_DEVICE_VERSION
  std::string driver_version;  // CL_DRIVER_VERSION
  std::string c_version;       // CL_DEVICE_OPENCL_C_VERSION
  unsigned compute_units = 0;
  size_t max_work_group_size = 0;
  unsigned long long global_mem_bytes = 0;
  unsigned long long max_alloc_bytes = 0;
  bool image_support = false;
};

// How kernels are built and launched on a device (a per-device table with defaults, see
// host/src/opencl/device_tuning.cpp; $SSAO_LOCAL_SIZE and $SSAO_LLVM_OPTIONS override it).
struct DeviceTuning {
  unsigned local_x = 64, local_y = 4;  // the work-group shape of every kernel
  std::string llvm_options;            // for a driver that compiles with an in-process LLVM
};

// All devices of all platforms. Throws ssao::Error when no OpenCL platform exists, with a
// message naming the package to install.
std::vector<DeviceInfo> listDevices();

// A chosen device with its context, an in-order queue and a program cache. Errors, OpenCL's
// among them, throw ssao::Error.
class Device {
 public:
  // `selector` empty: the first GPU, else the first CPU device. Otherwise the first device whose
  // "platform / device" name contains `selector` (case-insensitive). Its own profiling queue.
  explicit Device(const std::string& selector = "");
  // The caller's own device, context and in-order queue (each retained, released with the
  // Device): every command of the effects made on it is enqueued on that queue. Timings come
  // from it only when it was created with CL_QUEUE_PROFILING_ENABLE.
  Device(cl_context context, cl_device_id device, cl_command_queue queue);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  const DeviceInfo& info() const;
  const DeviceTuning& tuning() const;
  bool profiling() const;  // the queue records profiling events

  // The OpenCL objects, owned by the Device (retain them to keep them longer).
  cl_context context() const;
  cl_device_id id() const;
  cl_command_queue queue() const;

  // The library's side of the device (an incomplete type outside it).
  DeviceState& state() const { return *state_; }

 private:
  std::unique_ptr<DeviceState> state_;
};

}  // namespace ssao
SSAO_PUBLIC_END
