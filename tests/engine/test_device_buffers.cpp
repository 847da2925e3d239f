// The effect on the caller's own OpenCL context, queue and buffers (ssao_device_from_cl,
// ssao_render_cl; SSAOEffect::renderBuffers): the same AO as from host arrays, the caller's wait
// list honoured, and no host transfer, blocking call or queue of the library's own in a frame
// (counted by cl_calls.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "cl_calls.hpp"
#include "ssao/device.hpp"
#include "ssao/effect.hpp"
#include "ssao/method.hpp"
#include "ssao/ssao.h"
#include "test_inputs.hpp"

namespace ssao::testing {
namespace {

constexpr int kW = 53, kH = 37;  // not a multiple of the work-group
constexpr size_t kPixels = static_cast<size_t>(kW) * kH;

// The caller's side: its context and queue (no profiling, as an engine's would often be) on
// the device the tests use, and its buffers.
struct Engine {
  cl_device_id device = nullptr;
  cl_context context = nullptr;
  cl_command_queue queue = nullptr;
  std::vector<cl_mem> buffers;

  explicit Engine(cl_command_queue_properties properties = 0) {
    const char* selector = std::getenv("SSAO_DEVICE");
    Device chosen(selector ? selector : "");
    device = chosen.id();
    cl_int err = CL_SUCCESS;
    context = clCreateContext(nullptr, 1, &device, nullptr, nullptr, &err);
    EXPECT_EQ(err, CL_SUCCESS);
    queue = clCreateCommandQueue(context, device, properties, &err);
    EXPECT_EQ(err, CL_SUCCESS);
  }
  ~Engine() {
    for (cl_mem b : buffers) clReleaseMemObject(b);
    if (queue) clReleaseCommandQueue(queue);
    if (context) clReleaseContext(context);
  }
  cl_mem buffer(size_t floats, const float* values = nullptr) {
    cl_int err = CL_SUCCESS;
    const cl_mem_flags flags = CL_MEM_READ_WRITE | (values ? CL_MEM_COPY_HOST_PTR : 0);
    cl_mem b =
        clCreateBuffer(context, flags, floats * sizeof(float), const_cast<float*>(values), &err);
    EXPECT_EQ(err, CL_SUCCESS);
    buffers.push_back(b);
    return b;
  }
  std::vector<float> read(cl_mem b, size_t floats) {
    std::vector<float> out(floats);
    EXPECT_EQ(clEnqueueReadBuffer(queue, b, CL_TRUE, 0, floats * sizeof(float), out.data(), 0,
                                  nullptr, nullptr),
              CL_SUCCESS);
    return out;
  }
};

struct Effect {
  ssao_device device = nullptr;
  ssao_effect effect = nullptr;
  explicit Effect(const Engine& engine) {
    device = ssao_device_from_cl(engine.context, engine.device, engine.queue);
    EXPECT_NE(device, nullptr) << ssao_last_error();
    effect = ssao_effect_new(device, kW, kH);
    EXPECT_NE(effect, nullptr) << ssao_last_error();
  }
  ~Effect() {
    ssao_effect_release(effect);
    ssao_device_release(device);
  }
};

cl_int status(cl_event event) {
  cl_int s = CL_COMPLETE;
  clGetEventInfo(event, CL_EVENT_COMMAND_EXECUTION_STATUS, sizeof(s), &s, nullptr);
  return s;
}

TEST(DeviceBuffers, SameAoAsFromHostArraysAfterTheWaitList) {
  Engine engine;
  const auto depth = structuredRandomDepth(kW, kH, 11);
  const auto normals = randomNormals(kW, kH, 12);
  for (const char* preset : {"default", "hq", "gtao"})
    for (const bool with_normals : {false, true}) {
      SCOPED_TRACE(std::string(preset) + (with_normals ? " with normals" : " without normals"));
      Effect fx(engine);
      ASSERT_EQ(ssao_effect_set(fx.effect, "preset", preset), 0) << ssao_last_error();
      ASSERT_EQ(ssao_effect_set(fx.effect, "seed", "7"), 0);
      const float* host_normals = with_normals ? &normals[0].x : nullptr;
      std::vector<float> expected(kPixels);
      ASSERT_EQ(ssao_render_host(fx.effect, depth.data(), host_normals, expected.data()), 0)
          << ssao_last_error();

      cl_mem d = engine.buffer(kPixels, depth.data());
      cl_mem n = with_normals ? engine.buffer(3 * kPixels, host_normals) : nullptr;
      cl_mem ao = engine.buffer(kPixels);
      cl_int err = CL_SUCCESS;
      cl_event gate = clCreateUserEvent(engine.context, &err);
      ASSERT_EQ(err, CL_SUCCESS);
      cl_event done = nullptr;
      ASSERT_EQ(ssao_render_cl(fx.effect, d, n, ao, 1, &gate, &done), 0) << ssao_last_error();
      ASSERT_NE(done, nullptr);
      clFlush(engine.queue);
      EXPECT_NE(status(done), CL_COMPLETE) << "the frame ran before its wait list";
      clSetUserEventStatus(gate, CL_COMPLETE);
      ASSERT_EQ(clWaitForEvents(1, &done), CL_SUCCESS);
      EXPECT_EQ(engine.read(ao, kPixels), expected);
      clReleaseEvent(done);
      clReleaseEvent(gate);
    }
}

TEST(DeviceBuffers, FramesBackToBackMoveNothingThroughTheHostAndWaitForNothing) {
  Engine engine;
  Effect fx(engine);
  ASSERT_EQ(ssao_effect_set(fx.effect, "r_half_scale_ssao", "1"), 0);
  const auto depth = structuredRandomDepth(kW, kH, 13);
  const auto normals = randomNormals(kW, kH, 14);
  cl_mem d = engine.buffer(kPixels, depth.data());
  cl_mem n = engine.buffer(3 * kPixels, &normals[0].x);
  cl_mem ao = engine.buffer(kPixels);
  // The first frame builds the kernels and uploads their constant tables, each smaller than a
  // parameter block; it reads nothing back and waits for nothing either.
  startCounting(engine.queue);
  cl_event previous = nullptr;
  ASSERT_EQ(ssao_render_cl(fx.effect, d, n, ao, 0, nullptr, &previous), 0) << ssao_last_error();
  const ClCalls first = stopCounting();
  EXPECT_EQ(first.host_reads + first.blocking + first.other_queues, 0);
  EXPECT_LE(first.largest_write, 4096u);
  startCounting(engine.queue);
  for (int frame = 0; frame < 3; ++frame) {
    cl_event next = nullptr;
    ASSERT_EQ(ssao_render_cl(fx.effect, d, n, ao, 1, &previous, &next), 0) << ssao_last_error();
    clReleaseEvent(previous);
    previous = next;
  }
  const ClCalls calls = stopCounting();
  EXPECT_EQ(calls.host_reads, 0);
  EXPECT_EQ(calls.host_writes, 0) << "largest " << calls.largest_write << " bytes";
  EXPECT_EQ(calls.blocking, 0);
  EXPECT_EQ(calls.other_queues, 0);
  EXPECT_GE(calls.kernels, 3 * 4);  // normals, ray casting, two blur passes at least
  ASSERT_EQ(clWaitForEvents(1, &previous), CL_SUCCESS);
  clReleaseEvent(previous);
  std::vector<float> expected(kPixels);
  ASSERT_EQ(ssao_render_host(fx.effect, depth.data(), &normals[0].x, expected.data()), 0);
  EXPECT_EQ(engine.read(ao, kPixels), expected);
}

TEST(DeviceBuffers, HardwareDepthIsLinearisedOnTheDevice) {
  Engine engine;
  Effect fx(engine);
  const float near_z = 0.5f, far_z = 80.0f;
  ASSERT_EQ(ssao_effect_set_camera(fx.effect, 70.0f, near_z, far_z, nullptr), 0);
  ASSERT_EQ(ssao_effect_set(fx.effect, "depth_encoding", "reversed_z"), 0);
  std::vector<float> reversed = structuredRandomDepth(kW, kH, 17);
  for (float& z : reversed)  // 1 at near, 0 at far: near / z scaled
    z = z < far_z ? (near_z * far_z / z - near_z) / (far_z - near_z) : 0.0f;
  std::vector<float> expected(kPixels);
  ASSERT_EQ(ssao_render_host(fx.effect, reversed.data(), nullptr, expected.data()), 0)
      << ssao_last_error();
  cl_mem d = engine.buffer(kPixels, reversed.data()), ao = engine.buffer(kPixels);
  startCounting(engine.queue);
  cl_event done = nullptr;
  ASSERT_EQ(ssao_render_cl(fx.effect, d, nullptr, ao, 0, nullptr, &done), 0) << ssao_last_error();
  const ClCalls calls = stopCounting();
  EXPECT_EQ(calls.host_reads + calls.blocking, 0);
  ASSERT_EQ(clWaitForEvents(1, &done), CL_SUCCESS);
  clReleaseEvent(done);
  const std::vector<float> got = engine.read(ao, kPixels);
  EXPECT_EQ(got, expected);
  EXPECT_LT(*std::min_element(got.begin(), got.end()), 1.0f);  // not all sky
}

TEST(DeviceBuffers, QualityOffWritesOpenEverywhere) {
  Engine engine;
  Effect fx(engine);
  ASSERT_EQ(ssao_effect_set(fx.effect, "r_ssao_quality", "0"), 0);
  const auto depth = structuredRandomDepth(kW, kH, 16);
  const std::vector<float> dark(kPixels, 0.25f);
  cl_mem d = engine.buffer(kPixels, depth.data()), ao = engine.buffer(kPixels, dark.data());
  cl_event done = nullptr;
  ASSERT_EQ(ssao_render_cl(fx.effect, d, nullptr, ao, 0, nullptr, &done), 0) << ssao_last_error();
  ASSERT_EQ(clWaitForEvents(1, &done), CL_SUCCESS);
  clReleaseEvent(done);
  EXPECT_EQ(engine.read(ao, kPixels), std::vector<float>(kPixels, 1.0f));
}

TEST(DeviceBuffers, ErrorsNameTheBuffer) {
  Engine engine;
  Effect fx(engine);
  cl_mem small = engine.buffer(kPixels - 1);
  cl_mem d = engine.buffer(kPixels), ao = engine.buffer(kPixels);
  const auto fails = [&](cl_mem depth, cl_mem normals, cl_mem out, const char* message) {
    cl_event event = nullptr;
    EXPECT_NE(ssao_render_cl(fx.effect, depth, normals, out, 0, nullptr, &event), 0) << message;
    EXPECT_NE(std::string(ssao_last_error()).find(message), std::string::npos) << ssao_last_error();
    EXPECT_EQ(event, nullptr);
  };
  fails(small, nullptr, ao, "depth buffer holds");
  fails(d, small, ao, "normals buffer holds");
  fails(d, nullptr, small, "ao buffer holds");
  fails(nullptr, nullptr, ao, "no depth");
  Engine other;
  cl_mem foreign = other.buffer(kPixels);
  fails(foreign, nullptr, ao, "depth buffer belongs to another OpenCL context");

  ssao_device reference = ssao_device_new("reference");
  ssao_effect on_host = ssao_effect_new(reference, kW, kH);
  EXPECT_NE(ssao_render_cl(on_host, d, nullptr, ao, 0, nullptr, nullptr), 0);
  EXPECT_NE(std::string(ssao_last_error()).find("OpenCL effect"), std::string::npos)
      << ssao_last_error();
  ssao_effect_release(on_host);
  ssao_device_release(reference);
}

TEST(DeviceBuffers, AQueueWithoutProfilingReportsNoTimings) {
  Engine engine;
  Device device(engine.context, engine.device, engine.queue);
  EXPECT_FALSE(device.profiling());
  auto effect = makeOpenCLEffect(device, kW, kH);
  EXPECT_FALSE(effect->deviceTiming());
  const auto depth = structuredRandomDepth(kW, kH, 15);
  cl_mem d = engine.buffer(kPixels, depth.data()), ao = engine.buffer(kPixels);
  FrameInput frame;
  frame.width = kW;
  frame.height = kH;
  cl_event done =
      effect->renderBuffers(frame, {d, nullptr, ao}, kDefaultSSAOSettings, ConfigVars{});
  clReleaseEvent(done);
  const auto timings = effect->timings();
  ASSERT_FALSE(timings.empty());
  for (const KernelTiming& t : timings) EXPECT_TRUE(std::isnan(t.device_ms)) << t.name;

  Engine profiled(CL_QUEUE_PROFILING_ENABLE);
  Device timed(profiled.context, profiled.device, profiled.queue);
  EXPECT_TRUE(timed.profiling());
}

// A driver may fill the profiling fields without measuring (Mesa's rusticl 22.3 writes 1 ns for
// every command): timings are then NaN, never passed off as a measurement.
TEST(DeviceBuffers, AProfilingQueueReportsMeasurementsOrNothing) {
  Engine engine(CL_QUEUE_PROFILING_ENABLE);
  Device device(engine.context, engine.device, engine.queue);
  auto effect = makeOpenCLEffect(device, kW, kH);
  const auto depth = structuredRandomDepth(kW, kH, 18);
  cl_mem d = engine.buffer(kPixels, depth.data()), ao = engine.buffer(kPixels);
  FrameInput frame;
  frame.width = kW;
  frame.height = kH;
  clReleaseEvent(
      effect->renderBuffers(frame, {d, nullptr, ao}, kDefaultSSAOSettings, ConfigVars{}));
  const auto timings = effect->timings();
  ASSERT_FALSE(timings.empty());
  const bool measured = !std::isnan(timings[0].device_ms);
  bool any_positive = false;
  for (const KernelTiming& t : timings) {
    EXPECT_EQ(!std::isnan(t.device_ms), measured) << t.name << ": all measured or none";
    if (measured) {
      EXPECT_GE(t.device_ms, 0.0) << t.name;
    }
    any_positive = any_positive || t.device_ms > 1e-6;
  }
  if (measured) {
    EXPECT_TRUE(any_positive) << "every pass measured 1 ns or less";
  }
}

TEST(DeviceBuffers, AnOutOfOrderQueueIsRefused) {
  Engine engine;
  cl_int err = CL_SUCCESS;
  cl_command_queue unordered = clCreateCommandQueue(engine.context, engine.device,
                                                    CL_QUEUE_OUT_OF_ORDER_EXEC_MODE_ENABLE, &err);
  if (err != CL_SUCCESS) GTEST_SKIP() << "the device has no out-of-order queues";
  EXPECT_EQ(ssao_device_from_cl(engine.context, engine.device, unordered), nullptr);
  EXPECT_NE(std::string(ssao_last_error()).find("out of order"), std::string::npos)
      << ssao_last_error();
  clReleaseCommandQueue(unordered);
}

}  // namespace
}  // namespace ssao::testing
