#pragma once
#include <string>
#include <vector>

#include "ssao/gbuffer.hpp"

namespace ssao {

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
