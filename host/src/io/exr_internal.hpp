#pragma once
// What the EXR reading, writing and merging of exr_*.cpp share (ssao/exr_io.hpp is their API).
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>

#include <array>
#include <exception>
#include <functional>
#include <optional>
#include <set>
#include <string>

#include "ssao/error.hpp"
#include "ssao/exr_io.hpp"

namespace ssao::exr {

using ChannelSet = std::set<std::string>;

// exr_channels.cpp: channel names and detection.
ChannelSet channelNames(const Imf::ChannelList& list);
// Throws "EXR 'PATH' has no WHAT (channels: ...)".
[[noreturn]] void missing(const std::string& path, const std::string& what,
                          const ChannelSet& channels);
// Blender names a multilayer file's layers after the view layer, which need not be
// "ViewLayer": "<layer><suffix>" when exactly one channel ends with the suffix.
std::optional<std::string> uniqueEndingWith(const ChannelSet& channels, const std::string& suffix);
// The depth channel: `requested` if the file has it, else the first of kDepthChannels, else
// the one "<layer>.Depth.Z"; else throws.
std::string findDepth(const std::string& path, const std::string& requested,
                      const ChannelSet& channels);
// Normals are optional, so detection failing is not an error; naming a prefix that the
// file lacks is.
std::optional<std::array<std::string, 3>> findNormals(const std::string& path,
                                                      const std::string& requested,
                                                      const ChannelSet& channels);

// exr_defences.cpp: checks of a file before OpenEXR allocates from its header.
// The data window's size; throws for an empty or a far too large one.
ImageSize dataWindowSize(const std::string& path, const Imath::Box2i& window);
// Opening a file allocates from its header (line buffers, chunk offsets, decompression
// buffers), so the first part's header is read and checked on its own first. Not for devices
// and FIFOs, which cannot be read twice; OpenEXR refuses those itself.
void checkBeforeOpening(const std::string& path);

// exr_read.cpp.
// Slice::Make offsets the base pointer so the data window's top-left corner lands on
// element 0, whatever the window's origin.
void addSlice(Imf::FrameBuffer& frame, const std::string& channel, float* first,
              const Imath::Box2i& window, size_t x_stride);

// exr_write.cpp: runs write(stream) into a TemporaryFile and renames it to `path`; on any
// failure nothing is left behind and the message names `path`.
void writeViaTemporary(const std::string& path, const std::function<void(Imf::OStream&)>& write);

// read(), with the errors of OpenEXR and the standard library as "cannot read EXR 'PATH': ...".
template <typename F>
auto withReadErrors(const std::string& path, F&& read) {
  try {
    return read();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error("cannot read EXR '" + path + "': " + oneLine(e.what()));
  }
}

}  // namespace ssao::exr
