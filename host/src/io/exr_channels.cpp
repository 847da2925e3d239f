// Channel names and the detection of the G-buffer's channels among them.
#include <OpenEXR/ImfInputFile.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "io/exr_internal.hpp"

namespace ssao {
namespace exr {
namespace {

// Error messages list at most this many of a file's channels.
constexpr size_t kMaxListedChannels = 12;

std::string describe(const ChannelSet& channels) {
  if (channels.empty()) return "the file has no channels";
  std::string list = "channels: ";
  size_t listed = 0;
  for (const std::string& name : channels) {
    if (listed == kMaxListedChannels) {
      list += ", ... (" + std::to_string(channels.size() - listed) + " more)";
      break;
    }
    list += (listed++ ? ", " : "") + name;
  }
  return list;
}

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The three channels PREFIX.X/Y/Z or PREFIX.x/y/z, whichever the file has complete.
std::optional<std::array<std::string, 3>> normalTriple(const std::string& prefix,
                                                       const ChannelSet& channels) {
  for (const char* axes : {"XYZ", "xyz"}) {
    std::array<std::string, 3> names;
    bool complete = true;
    for (int i = 0; i < 3; ++i) {
      names[i] = prefix + "." + axes[i];
      complete = complete && channels.count(names[i]) > 0;
    }
    if (complete) return names;
  }
  return std::nullopt;
}

}  // namespace

[[noreturn]] void missing(const std::string& path, const std::string& what,
                          const ChannelSet& channels) {
  throw Error("EXR '" + path + "' has no " + what + " (" + describe(channels) + ")");
}

std::optional<std::string> uniqueEndingWith(const ChannelSet& channels, const std::string& suffix) {
  std::optional<std::string> found;
  for (const std::string& name : channels) {
    if (!endsWith(name, suffix)) continue;
    if (found) return std::nullopt;
    found = name;
  }
  return found;
}

std::string findDepth(const std::string& path, const std::string& requested,
                      const ChannelSet& channels) {
  if (!requested.empty()) {
    if (channels.count(requested) == 0)
      missing(path, "depth channel '" + requested + "'", channels);
    return requested;
  }
  for (const char* name : kDepthChannels) {
    if (channels.count(name)) return name;
  }
  if (auto name = uniqueEndingWith(channels, ".Depth.Z")) return *name;
  missing(path, "depth channel (looked for ViewLayer.Depth.Z, Z, depth.Z; name one with --depth)",
          channels);
}

std::optional<std::array<std::string, 3>> findNormals(const std::string& path,
                                                      const std::string& requested,
                                                      const ChannelSet& channels) {
  if (!requested.empty()) {
    if (auto names = normalTriple(requested, channels)) return names;
    missing(path, "normal channels '" + requested + ".X/Y/Z'", channels);
  }
  for (const char* prefix : {"ViewLayer.Normal", "N", "n"}) {
    if (auto names = normalTriple(prefix, channels)) return names;
  }
  for (const char* suffix : {".Normal.X", ".Normal.x"}) {
    if (auto x = uniqueEndingWith(channels, suffix)) {
      if (auto names = normalTriple(x->substr(0, x->size() - 2), channels)) return names;
    }
  }
  return std::nullopt;
}

ChannelSet channelNames(const Imf::ChannelList& list) {
  ChannelSet names;
  for (auto it = list.begin(); it != list.end(); ++it) names.insert(it.name());
  return names;
}

}  // namespace exr

std::vector<std::string> exrChannelNames(const std::string& path) {
  return exr::withReadErrors(path, [&] {
    exr::checkBeforeOpening(path);
    Imf::InputFile file(path.c_str());
    const exr::ChannelSet set = exr::channelNames(file.header().channels());
    return std::vector<std::string>(set.begin(), set.end());
  });
}

}  // namespace ssao
