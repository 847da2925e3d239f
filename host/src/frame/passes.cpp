#include "frame/passes.hpp"

#include <cassert>
#include <cstdio>

#include "ssao/error.hpp"

namespace ssao {

std::string defineIf(const char* name, bool on) {
  return on ? std::string(" -D ") + name : std::string();
}

bool boundFlag(int flag, Image image, const char* pass) {
  const bool bound = image != Image::None;
  if ((flag != 0) != bound)
    throw Error(std::string(pass) + ": the parameters say the optional image is " +
                (flag ? "bound" : "absent") + ", the pass says it is " +
                (bound ? "bound" : "absent"));
  return bound;
}

std::string define(const char* name, int value) {
  return std::string(" -D ") + name + "=" + std::to_string(value);
}

std::string defineFloats(const char* name, const std::vector<float>& values) {
  std::string list;
  char literal[32];
  for (const float v : values) {
    std::snprintf(literal, sizeof literal, "%s%af", list.empty() ? "" : ",", v);
    list += literal;
  }
  return std::string(" -D ") + name + "=" + list;
}

std::string rayDefines(const RaycastParams& p, const std::vector<glm::vec4>& directions) {
  assert(directions.size() == static_cast<size_t>(p.ray_count));
  std::vector<float> xyz;
  for (const glm::vec4& d : directions) xyz.insert(xyz.end(), {d.x, d.y, d.z});
  return define("RAY_COUNT", p.ray_count) + define("STEP_COUNT", p.step_count) +
         define("NEAR_STEP_COUNT", p.near_step_count) + defineIf("TILED_RANDOMIZATION", p.tiled) +
         defineIf("THIN_OCCLUDERS", p.thin_width_scale > 0.0f) +
         defineIf("ORTHOGRAPHIC", p.screen.ortho != 0) + defineFloats("RAY_DIRECTIONS", xyz);
}

}  // namespace ssao
