#pragma once
#include <CL/opencl.hpp>
#include <map>
#include <string>
#include <vector>

#include "ssao/export.hpp"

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

// A chosen device with its context, a profiling queue and a program cache.
class Device {
 public:
  // `selector` empty: the first GPU, else the first CPU device. Otherwise the first device whose
  // "platform / device" name contains `selector` (case-insensitive).
  explicit Device(const std::string& selector = "");
  // The caller's own device, context and in-order queue (each retained, released with the
  // Device): every command of the effects made on it is enqueued on that queue. Timings come
  // from it only when it was created with CL_QUEUE_PROFILING_ENABLE.
  Device(cl_context context, cl_device_id device, cl_command_queue queue);

  const DeviceInfo& info() const { return info_; }
  const DeviceTuning& tuning() const { return tuning_; }
  const cl::Context& context() const { return context_; }
  cl::CommandQueue& queue() { return queue_; }
  const cl::Device& device() const { return device_; }
  bool profiling() const { return profiling_; }  // the queue records profiling events

  // The program of the embedded kernel file `kernel_name` (cl/<kernel_name>.cl) built with
  // `-cl-std=CL1.2` plus `defines`. Built once per process and cached on disk (see
  // program_cache.hpp). A build failure throws ssao::Error with device, options and log.
  const cl::Program& program(const std::string& kernel_name, const std::string& defines = "");

 private:
  void tune();  // the device's tuning and compiler options

  cl::Device device_;
  cl::Context context_;
  cl::CommandQueue queue_;
  DeviceInfo info_;
  DeviceTuning tuning_;
  bool profiling_ = false;
  std::map<std::string, cl::Program> programs_;
  std::string compiler_tag_;  // build options that key programs on the compiler's tuning
};

// Milliseconds between a finished event's START and END (profiling queue).
double eventMilliseconds(const cl::Event& event);

}  // namespace ssao
SSAO_PUBLIC_END
