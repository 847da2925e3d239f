#include "ssao/gbuffer.hpp"

namespace ssao {

FrameInput GBuffer::view(const Camera& camera, const FrameOptions& options) const {
  FrameInput frame;
  frame.width = width;
  frame.height = height;
  frame.depth = depth.data();
  if (options.normals && !normals.empty()) frame.normals = normals.data();
  if (options.terrain && !terrain_depth.empty()) frame.terrain_depth = terrain_depth.data();
  frame.normal_space = options.normal_space;
  frame.depth_encoding = options.depth_encoding;
  frame.camera = camera;
  frame.sky_depth = options.sky_depth;
  frame.seed = options.seed;
  return frame;
}

}  // namespace ssao
