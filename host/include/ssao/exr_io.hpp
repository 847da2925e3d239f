#pragma once
#include <string>
#include <vector>

#include "ssao/export.hpp"
#include "ssao/gbuffer.hpp"

SSAO_PUBLIC_BEGIN
namespace ssao {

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

// The data window's size of an EXR (reads its header only). Throws ssao::Error.
struct ImageSize {
  int width = 0, height = 0;
};
ImageSize exrImageSize(const std::string& path);

// True when `path` reads as a whole EXR of the expected size: its header, its offset table and
// its last chunk (a file cut short by a crash or a full disk, or any other file, is not).
bool isCompleteExr(const std::string& path, ImageSize expected);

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

// How writeMergedExr adds the AO to a copy of its input.
struct MergeOptions {
  // The AO layer's name: its one channel is LAYER.Y, after the input's view-layer prefix when it
  // is a Blender multilayer file (ViewLayer.Depth.Z -> ViewLayer.SSAO.Y), so that compositors
  // show it as a pass.
  std::string layer = "SSAO";
  bool half = false;  // the AO as HALF instead of FLOAT
  // One of exrCompressionNames(); empty: the input's compression.
  std::string compression;
};

// The compressions by name ("none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a",
// "dwaa", "dwab"), comma-separated, for messages and --help.
std::string exrCompressionNames();
bool isExrCompressionName(const std::string& name);

// The channel writeMergedExr adds to `input` (reads its header only). Throws ssao::Error when
// the layer would collide with a channel the file has (a renderer's own AO pass, say), or when
// the file cannot be merged into: several parts, deep data, subsampled channels.
std::string mergedAoChannel(const std::string& input, const MergeOptions& options);

// Writes `output` as a copy of the EXR `input`: every channel with its pixel type and bytes,
// every header attribute, plus `ao` (the data window's size, row 0 = top) as the channel
// mergedAoChannel() names. A tiled input is written as scan lines (its "tiles" attribute
// goes); every other attribute stays. Via a temporary file renamed into place.
void writeMergedExr(const std::string& input, const std::string& output,
                    const std::vector<float>& ao, const MergeOptions& options);

// Worker threads of OpenEXR's global pool, which decompresses and compresses chunks in parallel
// for every read and write here (0: none, OpenEXR's default).
void setExrThreadCount(int threads);

}  // namespace ssao
SSAO_PUBLIC_END
