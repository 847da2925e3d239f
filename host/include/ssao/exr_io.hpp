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

// Writes a single FLOAT channel (default "Y") to an EXR, via a temporary file renamed into
// place, so a failed write leaves nothing behind. Optional note -> "Note" attribute.
void writeSingleChannelExr(const std::string& path, int width, int height,
                           const std::vector<float>& values, const std::string& channel = "Y",
                           const std::string& note = "");

}  // namespace ssao
