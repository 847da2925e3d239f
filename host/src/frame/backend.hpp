#pragma once
// What runs a frame's passes: the OpenCL device (opencl/backend.cpp) or the C++ reference
// (reference/backend.cpp). A backend holds the frame's images and runs one pass at a time; the
// order of the passes and their names are the plan's (frame/plan.hpp).
#include <CL/cl.h>

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "frame/plan.hpp"

namespace ssao {

// A frame in the caller's OpenCL buffers (SSAOEffect::renderBuffers): what an OpenCL backend
// adds. Nothing here blocks or moves data through the host.
class DeviceBuffersIO {
 public:
  virtual ~DeviceBuffersIO() = default;
  // The commands after this wait for `events` (the queue is in order).
  virtual void waitFor(const std::vector<cl_event>& events) = 0;
  // `image` is read from `buffer` in this frame (one float a pixel). `what` names the buffer in
  // errors: one too small for the frame, or of another context.
  virtual void adopt(Image image, cl_mem buffer, const char* what) = 0;
  // `image` (normals, planar) filled from `xyz` (three floats a pixel, interleaved).
  virtual void importNormals(Image image, cl_mem xyz, const char* what) = 0;
  // `image` copied into `out`, or `out` filled with 1 when `image` is Image::None; the event of
  // that command (retained for the caller).
  virtual cl_event exportTo(Image image, cl_mem out, const char* what) = 0;
};

class Backend {
 public:
  virtual ~Backend() = default;

  // A new frame on these screens: images are (re)allocated on first use at their shape's size,
  // and the timings start again.
  virtual void begin(const FramePlan& plan) = 0;
  virtual void upload(Image image, const float* values) = 0;
  virtual void uploadNormals(Image image, const glm::vec3* normals) = 0;
  virtual void run(const Pass& pass) = 0;
  virtual std::vector<float> download(Image image) = 0;
  // The milliseconds of each pass run since begin(), in order.
  virtual std::vector<double> milliseconds() = 0;

  virtual std::string name() const = 0;
  virtual bool deviceTiming() const = 0;
  // Null when the backend has no device buffers (the C++ reference).
  virtual DeviceBuffersIO* deviceBuffers() { return nullptr; }
};

std::unique_ptr<Backend> makeOpenCLBackend(Device& device);
std::unique_ptr<Backend> makeReferenceBackend();

}  // namespace ssao
