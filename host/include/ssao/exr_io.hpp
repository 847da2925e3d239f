#pragma once
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ssao {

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

// The depth channels looked for, in this order, when none is named: Blender multilayer,
// single-layer, Nuke.
constexpr const char* kDepthChannels[] = {"ViewLayer.Depth.Z", "Z", "depth.Z"};

// Reads a G-buffer with the OpenEXR C++ API (any channel names, HALF or FLOAT, data windows
// that do not start at 0). Detection order when a channel is not named: Blender multilayer
// (ViewLayer.Depth.Z, ViewLayer.Normal.X/Y/Z), single-layer Z with N.X/N.Y/N.Z (or lower-case
// n.x/...), Nuke's depth.Z. Normals are optional; a missing depth, a named channel that is
// absent, or an unreadable file throws ssao::Error with a one-line message.
GBuffer readGBuffer(const std::string& path, const ChannelRequest& request);

// Named FLOAT channels of one EXR, all of the data window's size (row 0 = top).
struct ExrChannels {
  int width = 0;
  int height = 0;
  std::vector<std::string> names;          // as requested, in order
  std::vector<std::vector<float>> values;  // one per name
  const std::vector<float>& operator[](const std::string& name) const;
};

// Reads the named channels (HALF or FLOAT, any data window). A missing channel or an
// unreadable file throws ssao::Error listing the channels the file does have.
ExrChannels readExrChannels(const std::string& path, const std::vector<std::string>& names);

// All channel names of an EXR (sorted), for channel detection by callers.
std::vector<std::string> exrChannelNames(const std::string& path);

// Writes FLOAT channels via a temporary file renamed into place (nothing is left behind on
// failure). Optional note -> "Note" string attribute.
void writeExr(const std::string& path, const ExrChannels& image, const std::string& note = "");

// Writes a single FLOAT channel (default "Y") to an EXR, via a temporary file renamed into
// place, so a failed write leaves nothing behind. Optional note -> "Note" attribute.
void writeSingleChannelExr(const std::string& path, int width, int height,
                           const std::vector<float>& values, const std::string& channel = "Y",
                           const std::string& note = "");

}  // namespace ssao
