// The frame's passes on an OpenCL device: one buffer per image, allocated on first use at its
// shape's size and reused across frames.
#include "frame/backend.hpp"

#include <CL/opencl.hpp>
#include <algorithm>
#include <limits>

#include "opencl/device_state.hpp"
#include "opencl/kernels.hpp"
#include "ssao/error.hpp"

namespace ssao {
namespace {

// f(), its OpenCL errors as ssao::Error: no cl::Error leaves the library.
template <typename F>
auto checked(F&& f) {
  try {
    return f();
  } catch (const cl::Error& e) {
    throw openCLError("OpenCL error", e);
  }
}

constexpr double kOneNanosecond = 1e-6;  // in milliseconds

class OpenCLBackend final : public Backend, public DeviceBuffersIO {
 public:
  explicit OpenCLBackend(Device& device) : device_(device.state()), kernels_(device) {}

  void begin(const FramePlan& plan) override {
    sizes_ = imageSizes(plan);
    events_.clear();
    for (Slot& slot : slots_)
      if (slot.adopted) slot = Slot{};  // the caller's buffer was for its frame alone
  }

  void upload(Image image, const float* values) override {
    checked([&] {
      device_.queue().enqueueWriteBuffer(buffer(image), CL_TRUE, 0, bytes(image), values);
    });
  }

  void uploadNormals(Image image, const glm::vec3* normals) override {
    checked([&] {
      const std::vector<float> planar = planarNormals(normals, pixels(image));
      device_.queue().enqueueWriteBuffer(buffer(image), CL_TRUE, 0, bytes(image), planar.data());
    });
  }

  void run(const Pass& pass) override {
    events_.push_back(checked([&] {
      std::vector<const cl::Buffer*> images;
      forEachImage(pass.op,
                   [&](const ImageUse& use) { images.push_back(bufferOrNull(use.image)); });
      return kernels_.run(pass.op, images);
    }));
  }

  std::vector<float> download(Image image) override {
    return checked([&] {
      std::vector<float> out(pixels(image) * imageShape(image).channels);
      device_.queue().enqueueReadBuffer(buffer(image), CL_TRUE, 0, bytes(image), out.data());
      return out;
    });
  }

  // NaN for each pass when the queue does not profile, or when no event of the frame lasted
  // more than a nanosecond: a driver that fills the fields without measuring (Mesa's rusticl
  // 22.3 writes the counters 0, 1, 2, 3 as queued, submit, start and end). No pass of the
  // effect runs in a nanosecond on any device.
  std::vector<double> milliseconds() override {
    return checked([&] {
      std::vector<double> ms(events_.size(), std::numeric_limits<double>::quiet_NaN());
      if (!device_.profiling()) return ms;
      device_.queue().finish();
      bool measured = false;
      for (size_t i = 0; i < events_.size(); ++i) {
        ms[i] = eventMilliseconds(events_[i]);
        measured = measured || ms[i] > kOneNanosecond;
      }
      if (!measured) std::fill(ms.begin(), ms.end(), std::numeric_limits<double>::quiet_NaN());
      return ms;
    });
  }

  std::string name() const override {
    return device_.info().platform + " / " + device_.info().name;
  }
  bool deviceTiming() const override { return device_.profiling(); }
  DeviceBuffersIO* deviceBuffers() override { return this; }

  void waitFor(const std::vector<cl_event>& events) override {
    if (events.empty()) return;
    checked([&] {
      std::vector<cl::Event> wait;
      for (cl_event e : events) wait.emplace_back(e, true);
      device_.queue().enqueueBarrierWithWaitList(&wait);
    });
  }

  void adopt(Image image, cl_mem external, const char* what) override {
    checked([&] {
      Slot& slot = slots_[static_cast<size_t>(image)];
      slot.buffer = callerBuffer(external, bytes(image), what);
      slot.bytes = bytes(image);
      slot.adopted = true;
    });
  }

  // Three rectangle copies, one a plane: each pixel's x (then y, z) is a "row" of 4 bytes, 12
  // apart in the source and 4 apart in the plane.
  void importNormals(Image image, cl_mem xyz, const char* what) override {
    checked([&] {
      const size_t count = pixels(image);
      const cl::Buffer source = callerBuffer(xyz, bytes(image), what);
      for (size_t c = 0; c < 3; ++c)
        device_.queue().enqueueCopyBufferRect(source, buffer(image), {c * sizeof(float), 0, 0},
                                              {0, c * count, 0}, {sizeof(float), count, 1},
                                              3 * sizeof(float), 0, sizeof(float), 0);
    });
  }

  cl_event exportTo(Image image, cl_mem out, const char* what) override {
    return checked([&] {
      const size_t size = sizes_.full * sizeof(float);
      const cl::Buffer target = callerBuffer(out, size, what);
      cl::Event event;
      if (image == Image::None)
        device_.queue().enqueueFillBuffer(target, 1.0f, 0, size, nullptr, &event);
      else
        device_.queue().enqueueCopyBuffer(buffer(image), target, 0, 0, size, nullptr, &event);
      clRetainEvent(event());
      return event();
    });
  }

 private:
  // The caller's buffer, retained for as long as it is used, once it is known to be of this
  // context and to hold `size` bytes.
  cl::Buffer callerBuffer(cl_mem external, size_t size, const char* what) {
    if (!external) throw Error(std::string(what) + " buffer is NULL");
    cl::Buffer b(external, true);
    if (b.getInfo<CL_MEM_CONTEXT>()() != device_.context()())
      throw Error(std::string(what) + " buffer belongs to another OpenCL context");
    const size_t held = b.getInfo<CL_MEM_SIZE>();
    if (held < size)
      throw Error(std::string(what) + " buffer holds " + std::to_string(held) +
                  " bytes; the frame needs " + std::to_string(size));
    return b;
  }

  size_t pixels(Image image) const { return sizes_.of(image); }
  size_t bytes(Image image) const {
    return pixels(image) * imageShape(image).channels * sizeof(float);
  }
  cl::Buffer& buffer(Image image) {
    Slot& slot = slots_[static_cast<size_t>(image)];
    if (!slot.buffer() || slot.bytes != bytes(image)) {
      slot.bytes = bytes(image);
      slot.buffer = cl::Buffer(device_.context(), CL_MEM_READ_WRITE, slot.bytes);
    }
    return slot.buffer;
  }
  // Null for Image::None, an absent optional image.
  cl::Buffer* bufferOrNull(Image image) { return image == Image::None ? nullptr : &buffer(image); }

  struct Slot {
    cl::Buffer buffer;
    size_t bytes = 0;
    bool adopted = false;  // the caller's, for this frame
  };
  DeviceState& device_;
  Kernels kernels_;
  ImageSizes sizes_;
  Slot slots_[static_cast<size_t>(Image::Count)];
  std::vector<cl::Event> events_;
};

}  // namespace

std::unique_ptr<Backend> makeOpenCLBackend(Device& device) {
  return checked([&] { return std::make_unique<OpenCLBackend>(device); });
}

}  // namespace ssao
