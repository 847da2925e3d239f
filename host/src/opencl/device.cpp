#include <algorithm>
#include <cctype>
#include <regex>
#include <sstream>

#include "opencl/device_state.hpp"
#include "opencl/device_tuning.hpp"
#include "opencl/embedded_kernels.hpp"
#include "opencl/program_cache.hpp"
#include "ssao/error.hpp"

namespace ssao {
namespace {

const char* kNoPlatform =
    "no OpenCL platform found: install an OpenCL driver (on Debian: apt-get install "
    "pocl-opencl-icd for the CPU), or use --device reference";

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string typeName(cl_device_type t) {
  if (t & CL_DEVICE_TYPE_GPU) return "GPU";
  if (t & CL_DEVICE_TYPE_CPU) return "CPU";
  if (t & CL_DEVICE_TYPE_ACCELERATOR) return "accelerator";
  return "other";
}

DeviceInfo describe(const cl::Platform& platform, const cl::Device& d) {
  DeviceInfo i;
  i.platform = platform.getInfo<CL_PLATFORM_NAME>();
  i.name = d.getInfo<CL_DEVICE_NAME>();
  i.type = typeName(d.getInfo<CL_DEVICE_TYPE>());
  i.version = d.getInfo<CL_DEVICE_VERSION>();
  i.driver_version = d.getInfo<CL_DRIVER_VERSION>();
  i.c_version = d.getInfo<CL_DEVICE_OPENCL_C_VERSION>();
  i.compute_units = d.getInfo<CL_DEVICE_MAX_COMPUTE_UNITS>();
  i.max_work_group_size = d.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>();
  i.global_mem_bytes = d.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
  i.max_alloc_bytes = d.getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
  i.image_support = d.getInfo<CL_DEVICE_IMAGE_SUPPORT>();
  return i;
}

std::vector<cl::Platform> platforms() {
  std::vector<cl::Platform> list;
  try {
    cl::Platform::get(&list);
  } catch (const cl::Error&) {
    list.clear();  // ocl-icd reports "no platform" as an error code
  }
  if (list.empty()) throw Error(kNoPlatform);
  return list;
}

std::vector<cl::Device> devicesOf(const cl::Platform& p) {
  std::vector<cl::Device> list;
  try {
    p.getDevices(CL_DEVICE_TYPE_ALL, &list);
  } catch (const cl::Error&) {
    list.clear();  // a platform without devices is skipped, not fatal
  }
  return list;
}

// A program built from a cached binary is used only when every kernel in it can be created
// and is one that `source` declares; otherwise it is rebuilt from source (and the entry
// rewritten).
bool usableBinary(cl::Program& program, const std::string& source) {
  std::vector<cl::Kernel> kernels;
  if (program.createKernels(&kernels) != CL_SUCCESS || kernels.empty()) return false;
  for (const cl::Kernel& k : kernels) {
    std::string name = k.getInfo<CL_KERNEL_FUNCTION_NAME>();
    name.erase(std::find(name.begin(), name.end(), '\0'), name.end());
    const auto identifier = [](unsigned char c) { return std::isalnum(c) || c == '_'; };
    if (name.empty() || !std::all_of(name.begin(), name.end(), identifier)) return false;
    const std::regex declaration("(__)?kernel\\s+void\\s+" + name + "\\s*\\(");
    if (!std::regex_search(source, declaration)) return false;
  }
  return true;
}

}  // namespace

std::vector<DeviceInfo> listDevices() {
  std::vector<DeviceInfo> out;
  try {
    for (const cl::Platform& p : platforms())
      for (const cl::Device& d : devicesOf(p)) out.push_back(describe(p, d));
  } catch (const cl::Error& e) {
    throw openCLError("cannot list the OpenCL devices", e);
  }
  return out;
}

Device::Device(const std::string& selector) {
  // A blank selector is no selector: it would match every device, whatever its type.
  const bool blank = selector.find_first_not_of(" \t\n\r\f\v") == std::string::npos;
  const std::string want = blank ? std::string() : lower(selector);
  // Every platform and device is asked once: each query goes through the ICD loader to the
  // driver, and a run opens one device.
  struct Candidate {
    cl::Device device;
    cl_device_type type;
    DeviceInfo info;
  };
  std::vector<Candidate> candidates;
  try {
    for (const cl::Platform& p : platforms())
      for (const cl::Device& d : devicesOf(p))
        candidates.push_back({d, d.getInfo<CL_DEVICE_TYPE>(), describe(p, d)});
  } catch (const cl::Error& e) {
    throw openCLError("cannot list the OpenCL devices", e);
  }
  const Candidate* chosen = nullptr;
  if (want.empty()) {
    for (cl_device_type pass :
         {cl_device_type(CL_DEVICE_TYPE_GPU), cl_device_type(CL_DEVICE_TYPE_CPU),
          cl_device_type(CL_DEVICE_TYPE_ALL)})
      for (const Candidate& c : candidates)
        if (!chosen && (c.type & pass) != 0) chosen = &c;
  } else {
    for (const Candidate& c : candidates)
      if (!chosen && lower(c.info.platform + " / " + c.info.name).find(want) != std::string::npos)
        chosen = &c;
  }
  if (!chosen)
    throw Error(want.empty() ? std::string("no OpenCL device found: ") + kNoPlatform
                             : "no OpenCL device matches '" + selector + "' (see `ssao devices`)");
  try {
    cl::Context context(chosen->device);
    cl::CommandQueue queue(context, chosen->device, CL_QUEUE_PROFILING_ENABLE);
    state_ = std::make_unique<DeviceState>(chosen->device, context, queue, chosen->info, true);
  } catch (const cl::Error& e) {
    throw openCLError("cannot open OpenCL device " + chosen->info.name, e);
  }
}

Device::Device(cl_context context, cl_device_id device, cl_command_queue queue) {
  if (!context || !device || !queue)
    throw Error("adopted device: context, device and queue are required");
  try {
    // Retained: the caller may release its own references while the Device lives.
    const cl::Device d(device, true);
    const cl::CommandQueue q(queue, true);
    if (q.getInfo<CL_QUEUE_CONTEXT>()() != context || q.getInfo<CL_QUEUE_DEVICE>()() != device)
      throw Error("adopted device: the queue belongs to another context or device");
    const cl_command_queue_properties properties = q.getInfo<CL_QUEUE_PROPERTIES>();
    // The passes follow each other on the queue without events between them.
    if (properties & CL_QUEUE_OUT_OF_ORDER_EXEC_MODE_ENABLE)
      throw Error("adopted device: the queue is out of order; the effect needs an in-order queue");
    const DeviceInfo info = describe(cl::Platform(d.getInfo<CL_DEVICE_PLATFORM>(), true), d);
    state_ = std::make_unique<DeviceState>(d, cl::Context(context, true), q, info,
                                           (properties & CL_QUEUE_PROFILING_ENABLE) != 0);
  } catch (const cl::Error& e) {
    throw openCLError("adopted device", e);
  }
}

Device::~Device() = default;

const DeviceInfo& Device::info() const {
  return state_->info();
}
const DeviceTuning& Device::tuning() const {
  return state_->tuning();
}
bool Device::profiling() const {
  return state_->profiling();
}
cl_context Device::context() const {
  return state_->context()();
}
cl_device_id Device::id() const {
  return state_->device()();
}
cl_command_queue Device::queue() const {
  return state_->queue()();
}

DeviceState::DeviceState(cl::Device device, cl::Context context, cl::CommandQueue queue,
                         DeviceInfo info, bool profiling)
    : device_(std::move(device)),
      context_(std::move(context)),
      queue_(std::move(queue)),
      info_(std::move(info)),
      tuning_(tuningFor(info_)),
      profiling_(profiling) {
  if (tuning_.local_x * tuning_.local_y > info_.max_work_group_size)
    throw Error("work-group " + std::to_string(tuning_.local_x) + "x" +
                std::to_string(tuning_.local_y) + " exceeds the device's maximum of " +
                std::to_string(info_.max_work_group_size) + " (SSAO_LOCAL_SIZE)");
  compiler_tag_ = applyLLVMOptions(tuning_.llvm_options);
}

const cl::Program& DeviceState::program(const std::string& kernel_name,
                                        const std::string& defines) {
  const std::string options = "-cl-std=CL1.2" + (defines.empty() ? "" : " " + defines) +
                              (compiler_tag_.empty() ? "" : " " + compiler_tag_);
  const std::string memo = kernel_name + "|" + options;
  if (auto it = programs_.find(memo); it != programs_.end()) return it->second;

  const std::string source = embeddedKernelSource(kernel_name);
  const ProgramCache cache;
  const std::string key = ProgramCache::key(source, options, info_.platform + "/" + info_.name,
                                            info_.driver_version + "/" + info_.version);
  cl::Program program;
  if (auto binary = cache.load(key)) {
    try {
      program = cl::Program(context_, {device_}, cl::Program::Binaries{*binary});
      program.build({device_}, options.c_str());
      if (!usableBinary(program, source)) program = cl::Program();
    } catch (const cl::Error&) {
      program = cl::Program();  // stale or rejected binary: rebuild from source below
    }
  }
  if (!program()) {
    program = cl::Program(context_, source);
    try {
      program.build({device_}, options.c_str());
    } catch (const cl::Error&) {
      std::string log = program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device_);
      std::replace(log.begin(), log.end(), '\n', ' ');
      throw Error("OpenCL build of " + kernel_name + ".cl failed on " + info_.name + " (" +
                  info_.driver_version + ") with options '" + options + "': " + log);
    }
    const auto binaries = program.getInfo<CL_PROGRAM_BINARIES>();
    if (!binaries.empty()) cache.store(key, binaries.front());
  }
  return programs_.emplace(memo, program).first->second;
}

Error openCLError(const std::string& what, const cl::Error& e) {
  return Error(what + ": " + e.what() + " (" + std::to_string(e.err()) + ")");
}

double eventMilliseconds(const cl::Event& event) {
  const cl_ulong start = event.getProfilingInfo<CL_PROFILING_COMMAND_START>();
  const cl_ulong end = event.getProfilingInfo<CL_PROFILING_COMMAND_END>();
  return static_cast<double>(end - start) * 1e-6;
}

}  // namespace ssao
