#include "roofline.hpp"

#include <cmath>

#include "bench_frame.hpp"
#include "frame/plan.hpp"
#include "opencl/device_state.hpp"
#include "roofline_cl.hpp"  // kRooflineSource: bench/roofline.cl, embedded by CMake
#include "ssao/error.hpp"

namespace ssao::bench {
namespace {

double timeKernel(Device& device, cl::Kernel& kernel, const cl::NDRange& global, int warmup,
                  int repeat) {
  std::vector<double> ms;
  for (int i = 0; i < warmup + repeat; ++i) {
    cl::Event event;
    device.state().queue().enqueueNDRangeKernel(kernel, cl::NullRange, global, cl::NullRange,
                                                nullptr, &event);
    event.wait();
    if (i >= warmup) ms.push_back(eventMilliseconds(event));
  }
  return median(ms);
}

cl::Program buildProgram(Device& device, int rays, int steps) {
  cl::Program program(device.state().context(), kRooflineSource);
  const std::string options = "-cl-std=CL1.2 -D RAY_COUNT=" + std::to_string(rays) +
                              " -D STEP_COUNT=" + std::to_string(steps);
  try {
    program.build({device.state().device()}, options.c_str());
  } catch (const cl::Error&) {
    throw Error("bench/roofline.cl: " +
                program.getBuildInfo<CL_PROGRAM_BUILD_LOG>(device.state().device()));
  }
  return program;
}

// Unit-disk points of a Fibonacci spiral, as the ray casting's directions seen from above.
std::vector<float> diskDirections(int count) {
  std::vector<float> d;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double r = std::sqrt((i + 0.5) / count), a = i * golden;
    d.push_back(static_cast<float>(r * std::cos(a)));
    d.push_back(static_cast<float>(r * std::sin(a)));
  }
  return d;
}

}  // namespace

Roofline measureRoofline(Device& device, const std::vector<float>& depth, int width, int height,
                         float fov_x_deg, int warmup, int repeat) {
  const RayMarch& preset = defaultMethod().rays;
  Roofline r;
  r.gather_rays = preset.ray_count;
  r.gather_steps = preset.step_count;
  cl::Program program = buildProgram(device, r.gather_rays, r.gather_steps);
  const cl::Context& context = device.state().context();

  // Copy: 64 MiB each way (less where the device cannot allocate that much).
  const size_t max_bytes = static_cast<size_t>(device.info().max_alloc_bytes);
  const size_t bytes = std::min<size_t>(size_t{64} << 20, max_bytes / 2) / 16 * 16;
  cl::Buffer in(context, CL_MEM_READ_WRITE, bytes), out(context, CL_MEM_READ_WRITE, bytes);
  device.state().queue().enqueueFillBuffer(in, 1.0f, 0, bytes);
  cl::Kernel copy(program, "copy");
  copy.setArg(0, in);
  copy.setArg(1, out);
  const double copy_ms = timeKernel(device, copy, cl::NDRange(bytes / 16), warmup, repeat);
  r.bandwidth_gbps = 2.0 * bytes / (copy_ms * 1e6);

  // Gathers on the frame's depth buffer.
  std::vector<float> dirs = diskDirections(r.gather_rays);
  cl::Buffer depth_buf(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR,
                       depth.size() * sizeof(float), const_cast<float*>(depth.data()));
  cl::Buffer dir_buf(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, dirs.size() * sizeof(float),
                     dirs.data());
  cl::Buffer sums(context, CL_MEM_WRITE_ONLY, depth.size() * sizeof(float));
  cl::Kernel gathers(program, "depth_gathers");
  const float kx = 0.5f * width / std::tan(0.5f * fov_x_deg * static_cast<float>(M_PI) / 180.0f);
  gathers.setArg(0, depth_buf);
  gathers.setArg(1, dir_buf);
  gathers.setArg(2, sums);
  gathers.setArg(3, width);
  gathers.setArg(4, height);
  gathers.setArg(5, 1.0f);  // the Default instance's Radius
  gathers.setArg(6, kx);
  gathers.setArg(7, kDefaultSkyDepth);
  const double gather_ms = timeKernel(device, gathers, cl::NDRange(width, height), warmup, repeat);
  r.gather_rate_gps =
      static_cast<double>(width) * height * r.gather_rays * r.gather_steps / (gather_ms * 1e6);
  return r;
}

std::map<std::string, PassBound> passBounds(const FrameInput& frame, const SweepConfig& config,
                                            const Roofline& roofline) {
  const FramePlan plan = planFrame(frame, config.settings, config.vars, frame.width, frame.height);
  std::vector<Pass> passes = plan.render;
  const std::vector<Pass> blur = planBlur(plan, config.settings, config.settings.BlurPassCount);
  passes.insert(passes.end(), blur.begin(), blur.end());
  // Each pass's bound from its descriptor's cost; passes of one name (the blur's) add up.
  std::map<std::string, PassBound> bounds;
  for (const Pass& pass : passes) {
    const PassCost cost = passCost(pass.op);
    PassBound& b = bounds[pass.name];
    if (cost.gathers > 0.0) {
      b.kind = "gather";
      b.ms += cost.gathers / (roofline.gather_rate_gps * 1e6);
    } else if (cost.floats > 0.0) {
      b.kind = "memory";
      b.ms += cost.floats * sizeof(float) / (roofline.bandwidth_gbps * 1e6);
    }
  }
  return bounds;
}

}  // namespace ssao::bench
