#pragma once
// One frame's G-buffer as read from a file (ssao/frame_io.hpp, ssao/exr_io.hpp) or made by a
// program, and the FrameInput that views it.
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "ssao/camera.hpp"
#include "ssao/effect.hpp"
#include "ssao/export.hpp"

SSAO_PUBLIC_BEGIN
namespace ssao {

// Which channels to read. Empty strings mean "detect" (see readGBuffer).
struct ChannelRequest {
  std::string depth;          // e.g. "ViewLayer.Depth.Z", "Z", "depth.Z"
  std::string normal_prefix;  // e.g. "ViewLayer.Normal" -> .X/.Y/.Z (or .x/.y/.z)
  std::string terrain_depth;  // optional extra depth channel, read only when named
};

// What a frame takes besides the G-buffer's buffers and the camera.
struct FrameOptions {
  NormalSpace normal_space = NormalSpace::World;
  DepthEncoding depth_encoding = DepthEncoding::Linear;  // of the depth (not the terrain depth)
  float sky_depth = kDefaultSkyDepth;
  unsigned int seed = 0;
  bool normals = true;  // false: normals reconstructed from depth, even where the G-buffer has some
  bool terrain = true;  // false: no terrain depth, even where the G-buffer has one
};

// A G-buffer: planar depth (row 0 = top), optional normals and terrain depth, and the metadata
// a camera may be recovered from.
struct GBuffer {
  int width = 0;
  int height = 0;
  std::vector<float> depth;
  std::vector<glm::vec3> normals;    // empty when the file has none
  std::vector<float> terrain_depth;  // empty unless requested
  std::string depth_channel;
  std::string normal_channels;  // e.g. "ViewLayer.Normal.X/Y/Z"
  std::string note;             // the "Note" string attribute, if any
  // The standard OpenEXR attributes, if present, as stored: OpenEXR's camera space looks down
  // +Z (not -Z as Camera's does) and NDC is [0,1]^2 from the display window's top-left corner.
  // Converted from Imath's row-vector convention to glm's column vectors (p' = M * p).
  std::optional<glm::mat4> world_to_camera;
  std::optional<glm::mat4> world_to_ndc;

  // The frame of these buffers seen by `camera`: it points into them, so it is valid while the
  // G-buffer lives unchanged. Normals and terrain depth where the G-buffer has them and
  // `options` does not turn them off.
  FrameInput view(const Camera& camera, const FrameOptions& options = {}) const;
};

}  // namespace ssao
SSAO_PUBLIC_END
