#pragma once
// A Device's OpenCL objects in the C++ wrapper, its tuning and its programs: what the library's
// OpenCL code (the launchers, the backend) works with.
#include <CL/opencl.hpp>
#include <map>
#include <string>

#include "ssao/device.hpp"
#include "ssao/error.hpp"

namespace ssao {

class DeviceState {
 public:
  DeviceState(cl::Device device, cl::Context context, cl::CommandQueue queue, DeviceInfo info,
              bool profiling);

  const DeviceInfo& info() const { return info_; }
  const DeviceTuning& tuning() const { return tuning_; }
  const cl::Context& context() const { return context_; }
  cl::CommandQueue& queue() { return queue_; }
  const cl::Device& device() const { return device_; }
  bool profiling() const { return profiling_; }

  // The program of the embedded kernel file `kernel_name` (cl/<kernel_name>.cl) built with
  // `-cl-std=CL1.2` plus `defines`. Built once per process and cached on disk (see
  // program_cache.hpp). A build failure throws ssao::Error with device, options and log.
  const cl::Program& program(const std::string& kernel_name, const std::string& defines = "");

 private:
  cl::Device device_;
  cl::Context context_;
  cl::CommandQueue queue_;
  DeviceInfo info_;
  DeviceTuning tuning_;
  bool profiling_;
  std::map<std::string, cl::Program> programs_;
  std::string compiler_tag_;  // build options that key programs on the compiler's tuning
};

// An OpenCL error as the library reports it: "<what>: <call> (<code>)".
Error openCLError(const std::string& what, const cl::Error& e);

// Milliseconds between a finished event's START and END (profiling queue).
double eventMilliseconds(const cl::Event& event);

}  // namespace ssao
