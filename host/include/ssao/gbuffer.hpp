#pragma once
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ssao {

enum class NormalSpace { World, Camera };

// Which channels to read. Empty strings mean "detect" (see readGBuffer).
struct ChannelRequest {
  std::string depth;          // e.g. "ViewLayer.Depth.Z", "Z", "depth.Z"
  std::string normal_prefix;  // e.g. "ViewLayer.Normal" -> .X/.Y/.Z (or .x/.y/.z)
  std::string terrain_depth;  // optional extra depth channel, read only when named
};

// A G-buffer as read from an EXR: planar depth (row 0 = top), optional normals, and the
// metadata a camera may be recovered from.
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
};

}  // namespace ssao
