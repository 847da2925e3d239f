// The C API (ssao/ssao.h) over the C++ one: each call catches every exception at the boundary
// and keeps its message for ssao_last_error().
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "config/parse_number.hpp"
#include "ssao/device.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"
#include "ssao/method.hpp"
#include "ssao/ssao.h"

namespace {

thread_local std::string last_error;

// Runs f, turning any exception into a message and `failed`.
template <typename F, typename R>
R guarded(F&& f, R failed) {
  try {
    last_error.clear();
    return f();
  } catch (const std::bad_alloc&) {
    last_error = "out of memory";
  } catch (const std::exception& e) {
    last_error = e.what();
  } catch (...) {
    last_error = "unknown error";
  }
  return failed;
}

template <typename T>
T& required(T* handle, const char* what) {
  if (!handle) throw ssao::Error(std::string(what) + " is NULL");
  return *handle;
}

}  // namespace

struct ssao_device_ {
  std::shared_ptr<ssao::Device> opencl;  // null: the C++ reference
};

struct ssao_effect_ {
  std::shared_ptr<ssao::Device> opencl;  // keeps the device alive
  std::unique_ptr<ssao::SSAOEffect> effect;
  std::string preset;
  std::vector<std::pair<std::string, std::string>> sets;  // the SSAOSettings fields and variables
  ssao::EffectConfig config = ssao::configure("", {});
  ssao::Camera camera;
  ssao::NormalSpace normal_space = ssao::NormalSpace::Camera;
  float sky_depth = ssao::kDefaultSkyDepth;
  unsigned int seed = 0;
  ssao::DepthEncoding depth_encoding = ssao::DepthEncoding::Linear;

  // The frame but its arrays.
  ssao::FrameInput frame() const {
    ssao::FrameInput f;
    f.width = effect->width();
    f.height = effect->height();
    f.normal_space = normal_space;
    f.camera = camera;
    f.sky_depth = sky_depth;
    f.seed = seed;
    f.depth_encoding = depth_encoding;
    return f;
  }
};

extern "C" {

ssao_device ssao_device_new(const char* selector) {
  return guarded(
      [&] {
        auto device = std::make_unique<ssao_device_>();
        const std::string s = selector ? selector : "";
        if (s != "reference") device->opencl = std::make_shared<ssao::Device>(s);
        return device.release();
      },
      static_cast<ssao_device>(nullptr));
}

ssao_device ssao_device_from_cl(cl_context context, cl_device_id device, cl_command_queue queue) {
  return guarded(
      [&] {
        auto d = std::make_unique<ssao_device_>();
        d->opencl = std::make_shared<ssao::Device>(context, device, queue);
        return d.release();
      },
      static_cast<ssao_device>(nullptr));
}

void ssao_device_release(ssao_device device) {
  delete device;
}

ssao_effect ssao_effect_new(ssao_device device, int width, int height) {
  return guarded(
      [&] {
        const ssao_device_& d = required(device, "device");
        auto e = std::make_unique<ssao_effect_>();
        e->opencl = d.opencl;
        e->effect = d.opencl ? ssao::makeOpenCLEffect(*d.opencl, width, height)
                             : ssao::makeReferenceEffect(width, height);
        return e.release();
      },
      static_cast<ssao_effect>(nullptr));
}

void ssao_effect_release(ssao_effect effect) {
  delete effect;
}

int ssao_effect_set(ssao_effect effect, const char* name, const char* value) {
  return guarded(
      [&] {
        ssao_effect_& e = required(effect, "effect");
        const std::string n = &required(name, "name"), v = &required(value, "value");
        if (n == "preset") {
          e.config = ssao::configure(v, e.sets);
          e.preset = v;
        } else if (n == "seed") {
          e.seed = static_cast<unsigned int>(ssao::parseInteger(v, "seed", 0, 0xffffffffL));
        } else if (n == "normal_space") {
          e.normal_space = ssao::normalSpaceNamed(v, n);
        } else if (n == "sky_depth") {
          const double sky = ssao::parseReal(v, "sky_depth");
          if (!(sky > 0.0 && sky <= std::numeric_limits<float>::max()))
            throw ssao::Error("sky_depth must be > 0, not '" + v + "'");
          e.sky_depth = static_cast<float>(sky);
        } else if (n == "depth_encoding") {
          e.depth_encoding = ssao::depthEncodingNamed(v, n);
        } else {
          // Checked against a copy: a bad name or value leaves the effect as it was.
          auto sets = e.sets;
          sets.emplace_back(n, v);
          e.config = ssao::configure(e.preset, sets);
          e.sets = std::move(sets);
        }
        return 0;
      },
      -1);
}

int ssao_effect_set_camera(ssao_effect effect, float fov_x_deg, float near_z, float far_z,
                           const float cam_to_world[16]) {
  return guarded(
      [&] {
        ssao_effect_& e = required(effect, "effect");
        if (!(fov_x_deg > 0.0f && fov_x_deg < 180.0f))
          throw ssao::Error("camera: fov_x_deg must be in (0, 180)");
        if (!(near_z > 0.0f && near_z < far_z && std::isfinite(far_z)))
          throw ssao::Error("camera: near and far must satisfy 0 < near < far");
        ssao::Camera c;
        c.fov_x_deg = fov_x_deg;
        c.near_clip = near_z;
        c.far_clip = far_z;
        for (int r = 0; r < 4 && cam_to_world; ++r)
          for (int col = 0; col < 4; ++col) {
            const float m = cam_to_world[4 * r + col];
            if (!std::isfinite(m)) throw ssao::Error("camera: cam_to_world is not finite");
            c.cam_to_world[col][r] = m;  // glm is column-major
          }
        e.camera = c;
        return 0;
      },
      -1);
}

int ssao_render_host(ssao_effect effect, const float* depth, const float* normals, float* ao) {
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "normals are three packed floats");
  return guarded(
      [&] {
        ssao_effect_& e = required(effect, "effect");
        required(depth, "depth");
        required(ao, "ao");
        ssao::SSAOEffect& fx = *e.effect;
        ssao::FrameInput frame = e.frame();
        frame.depth = depth;
        frame.normals = reinterpret_cast<const glm::vec3*>(normals);
        fx.RenderSSAOEffect(frame, e.config.settings, e.config.vars);
        fx.BlurSSAO(e.config.settings);
        const std::vector<float> out = fx.ao();
        std::copy(out.begin(), out.end(), ao);
        return 0;
      },
      -1);
}

int ssao_render_cl(ssao_effect effect, cl_mem depth, cl_mem normals, cl_mem ao,
                   cl_uint num_events_in_wait_list, const cl_event* event_wait_list,
                   cl_event* event) {
  return guarded(
      [&] {
        ssao_effect_& e = required(effect, "effect");
        if (num_events_in_wait_list > 0 && !event_wait_list)
          throw ssao::Error("event_wait_list is NULL but num_events_in_wait_list is " +
                            std::to_string(num_events_in_wait_list));
        const std::vector<cl_event> wait(event_wait_list,
                                         event_wait_list + num_events_in_wait_list);
        const cl_event last =
            e.effect->renderBuffers(e.frame(), ssao::DeviceBuffers{depth, normals, ao},
                                    e.config.settings, e.config.vars, wait);
        if (event)
          *event = last;
        else
          clReleaseEvent(last);
        return 0;
      },
      -1);
}

const char* ssao_last_error(void) {
  return last_error.c_str();
}

}  // extern "C"
