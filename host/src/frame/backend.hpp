#pragma once
// What runs a frame's passes: the OpenCL device (opencl/backend.cpp) or the C++ reference
// (reference/backend.cpp). A backend holds the frame's images and runs one pass at a time; the
// order of the passes and their names are the plan's (frame/plan.hpp).
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "frame/plan.hpp"

namespace ssao {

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
};

std::unique_ptr<Backend> makeOpenCLBackend(Device& device);
std::unique_ptr<Backend> makeReferenceBackend();

}  // namespace ssao
