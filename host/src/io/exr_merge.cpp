// Merging: a copy of an input EXR with the AO added as a layer (--merge).
#include <Imath/half.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfName.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfVersion.h>

#include <string>
#include <utility>
#include <vector>

#include "io/exr_internal.hpp"

namespace ssao {

using namespace exr;

namespace {

// A copy of `header` without its tile description and chunk count, for writing it as scan lines
// of the output's own compression. Built anew rather than with Header::erase, which in
// OpenEXR 3.1 leaks the attribute it removes.
Imf::Header scanlineCopy(const Imf::Header& header) {
  Imf::Header copy;
  for (auto it = header.begin(); it != header.end(); ++it) {
    const std::string name = it.name();
    if (name != "tiles" && name != "chunkCount") copy.insert(name, it.attribute());
  }
  return copy;
}

const std::pair<const char*, Imf::Compression> kCompressions[] = {
    {"none", Imf::NO_COMPRESSION},   {"rle", Imf::RLE_COMPRESSION},
    {"zips", Imf::ZIPS_COMPRESSION}, {"zip", Imf::ZIP_COMPRESSION},
    {"piz", Imf::PIZ_COMPRESSION},   {"pxr24", Imf::PXR24_COMPRESSION},
    {"b44", Imf::B44_COMPRESSION},   {"b44a", Imf::B44A_COMPRESSION},
    {"dwaa", Imf::DWAA_COMPRESSION}, {"dwab", Imf::DWAB_COMPRESSION}};

// The view-layer prefix of a Blender multilayer file ("ViewLayer." when its one depth pass is
// ViewLayer.Depth.Z), else "".
std::string layerPrefix(const ChannelSet& channels) {
  const std::string pass = "Depth.Z";
  const auto depth = uniqueEndingWith(channels, "." + pass);
  return depth ? depth->substr(0, depth->size() - pass.size()) : std::string();
}

// A merge copies one part of flat pixels without subsampling; anything else is refused.
void checkMergeable(const std::string& path, const Imf::InputFile& file) {
  const std::string prefix = "cannot merge into EXR '" + path + "': ";
  if (Imf::isMultiPart(file.version()))
    throw Error(prefix + "it has several parts (only single-part files are merged)");
  if (Imf::isNonImage(file.version())) throw Error(prefix + "it holds deep data");
  const Imf::ChannelList& channels = file.header().channels();
  for (auto it = channels.begin(); it != channels.end(); ++it)
    if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
      throw Error(prefix + "channel '" + std::string(it.name()) + "' is subsampled");
}

std::string aoChannelFor(const std::string& path, const Imf::Header& header,
                         const MergeOptions& options) {
  const ChannelSet channels = channelNames(header.channels());
  const std::string layer = layerPrefix(channels) + options.layer;
  for (const std::string& name : channels)
    if (name == layer || name.compare(0, layer.size() + 1, layer + ".") == 0)
      throw Error("EXR '" + path + "' has a layer '" + layer + "' already (channel '" + name +
                  "'): choose another name with --layer");
  // OpenEXR cuts longer names short, which could make them collide.
  if (layer.size() + 2 > size_t(Imf::Name::MAX_LENGTH))
    throw Error("EXR '" + path + "': the AO channel '" + layer + ".Y' would be longer than " +
                std::to_string(Imf::Name::MAX_LENGTH) +
                " bytes, OpenEXR's limit: choose a shorter --layer");
  return layer + ".Y";
}

size_t pixelBytes(Imf::PixelType type) {
  return type == Imf::HALF ? 2 : 4;
}

void writeMerged(const std::string& input, Imf::InputFile& file, const std::string& output,
                 const std::vector<float>& ao, const MergeOptions& options) {
  Imf::Header header = file.header();
  const Imath::Box2i window = header.dataWindow();
  const ImageSize size = dataWindowSize(input, window);
  const size_t pixels = size_t(size.width) * size_t(size.height);
  if (ao.size() != pixels)
    throw Error("cannot merge into EXR '" + input + "': " + std::to_string(ao.size()) +
                " AO values for a " + std::to_string(size.width) + "x" +
                std::to_string(size.height) + " data window");
  const std::string ao_channel = aoChannelFor(input, header, options);

  // Every channel read at its own pixel type, so that it is written back bit for bit.
  Imf::FrameBuffer frame;
  std::vector<std::vector<char>> storage;  // moving a vector keeps its data where it is
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    const Imf::PixelType type = it.channel().type;
    storage.emplace_back(pixels * pixelBytes(type));
    frame.insert(it.name(),
                 Imf::Slice::Make(type, storage.back().data(), window, pixelBytes(type)));
  }
  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);

  for (const auto& [name, compression] : kCompressions)
    if (options.compression == name) header.compression() = compression;
  // The input's tiling and chunk count describe its own chunks, not the output's.
  header = scanlineCopy(header);
  if (header.hasType()) header.setType(Imf::SCANLINEIMAGE);
  // OpenEXR writes a channel only from a slice of its own type. Its Slice takes a non-const
  // pointer for both directions; an output file only reads.
  std::vector<half> ao_half;
  if (options.half) {
    ao_half.assign(ao.begin(), ao.end());
    header.channels().insert(ao_channel, Imf::Channel(Imf::HALF));
    frame.insert(ao_channel, Imf::Slice::Make(Imf::HALF, ao_half.data(), window, sizeof(half)));
  } else {
    header.channels().insert(ao_channel, Imf::Channel(Imf::FLOAT));
    frame.insert(ao_channel, Imf::Slice::Make(Imf::FLOAT, const_cast<float*>(ao.data()), window,
                                              sizeof(float)));
  }
  writeViaTemporary(output, [&](Imf::OStream& stream) {
    Imf::OutputFile out(stream, header);
    out.setFrameBuffer(frame);
    out.writePixels(size.height);
  });
}

}  // namespace

std::string exrCompressionNames() {
  std::string names;
  for (const auto& entry : kCompressions)
    names += (names.empty() ? "" : ", ") + std::string(entry.first);
  return names;
}

bool isExrCompressionName(const std::string& name) {
  for (const auto& entry : kCompressions)
    if (name == entry.first) return true;
  return false;
}

std::string mergedAoChannel(const std::string& input, const MergeOptions& options) {
  return withReadErrors(input, [&] {
    checkBeforeOpening(input);
    Imf::InputFile file(input.c_str());
    checkMergeable(input, file);
    return aoChannelFor(input, file.header(), options);
  });
}

void writeMergedExr(const std::string& input, const std::string& output,
                    const std::vector<float>& ao, const MergeOptions& options) {
  if (!options.compression.empty() && !isExrCompressionName(options.compression))
    throw Error("unknown EXR compression '" + options.compression + "' (one of " +
                exrCompressionNames() + ")");
  withReadErrors(input, [&] {
    checkBeforeOpening(input);
    Imf::InputFile file(input.c_str());
    checkMergeable(input, file);
    writeMerged(input, file, output, ao, options);
    return 0;
  });
}

}  // namespace ssao
