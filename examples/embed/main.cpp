// The effect on one synthetic frame: a floor meeting a wall, seen from 1 unit above the floor
// with the camera pitched 30° down. Prints the passes' device times and the mean AO; exits 1
// unless every AO value is a finite number in [0, 1].
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <ssao/device.hpp>
#include <ssao/effect.hpp>
#include <vector>

int main() try {
  const int w = 64, h = 48;
  ssao::Camera camera;  // 60° horizontal field of view, looking down -Z
  camera.cam_to_world = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f)),
                                    glm::radians(-30.0f), glm::vec3(1.0f, 0.0f, 0.0f));

  // Each pixel's ray, scaled to unit planar depth, hits the floor y = 0 or the wall z = -3.
  const glm::vec2 scale = ssao::screenScale(camera, w, h);
  const glm::vec3 eye(camera.cam_to_world[3]);
  const float none = std::numeric_limits<float>::infinity();
  std::vector<float> depth(w * h);
  std::vector<glm::vec3> normals(w * h);  // world space
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      glm::vec3 ray = glm::mat3(camera.cam_to_world) *
                      glm::vec3((2.0f * (x + 0.5f) / w - 1.0f) * scale.x,
                                (1.0f - 2.0f * (y + 0.5f) / h) * scale.y, -1.0f);
      float t_floor = ray.y < 0.0f ? -eye.y / ray.y : none;
      float t_wall = ray.z < 0.0f ? (-3.0f - eye.z) / ray.z : none;
      depth[y * w + x] = std::min(t_floor, t_wall);
      normals[y * w + x] = t_floor < t_wall ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
    }

  ssao::FrameInput frame;
  frame.width = w;
  frame.height = h;
  frame.depth = depth.data();
  frame.normals = normals.data();
  frame.camera = camera;

  ssao::Device device;
  auto effect = ssao::makeOpenCLEffect(device, w, h);
  effect->RenderSSAOEffect(frame, ssao::kDefaultSSAOSettings, ssao::ConfigVars{});
  effect->BlurSSAO(ssao::kDefaultSSAOSettings);

  std::printf("device: %s\n", effect->deviceName().c_str());
  for (const ssao::KernelTiming& t : effect->timings())
    std::printf("%-8s %8.3f ms\n", t.name.c_str(), t.device_ms);
  double sum = 0.0;
  for (float ao : effect->ao()) {
    if (!(ao >= 0.0f && ao <= 1.0f)) {  // false for NaN too
      std::fprintf(stderr, "AO value %g outside [0, 1]\n", ao);
      return 1;
    }
    sum += ao;
  }
  std::printf("mean AO %.4f\n", sum / (w * h));
  return 0;
} catch (const std::exception& e) {  // ssao::Error
  std::fprintf(stderr, "embed: %s\n", e.what());
  return 1;
}
