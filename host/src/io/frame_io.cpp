#include "ssao/frame_io.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <system_error>

#include "ssao/error.hpp"
#include "ssao/exr_io.hpp"

namespace ssao {
namespace {

struct FrameFileType {
  const char* name;       // for messages
  const char* extension;  // lower case, with the dot
  const char* magic;      // the file's first bytes
  size_t magic_size;
  GBuffer (*read)(const std::string& path, const ChannelRequest& request);
};

const FrameFileType kTypes[] = {
    {"OpenEXR", ".exr", "\x76\x2f\x31\x01", 4, readGBuffer},
};

std::string lowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

const FrameFileType* typeByExtension(const std::string& path) {
  const std::string extension = lowerExtension(path);
  for (const FrameFileType& type : kTypes)
    if (extension == type.extension) return &type;
  return nullptr;
}

// The first bytes of a regular file, or nothing when it cannot be read (it is read once more by
// its reader, which a FIFO or a device could not be).
std::optional<std::string> firstBytes(const std::string& path, size_t count) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string bytes(count, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(count));
  if (in.bad()) return std::nullopt;
  bytes.resize(static_cast<size_t>(in.gcount()));
  return bytes;
}

}  // namespace

GBuffer readFrame(const std::string& path, const ChannelRequest& request) {
  size_t longest = 0;
  for (const FrameFileType& type : kTypes) longest = std::max(longest, type.magic_size);
  if (const auto start = firstBytes(path, longest)) {
    for (const FrameFileType& type : kTypes)
      if (start->size() >= type.magic_size &&
          std::memcmp(start->data(), type.magic, type.magic_size) == 0)
        return type.read(path, request);
    throw Error("cannot read '" + path + "': not an OpenEXR file");  // of no type in kTypes
  }
  const FrameFileType* type = typeByExtension(path);
  return (type ? *type : kTypes[0]).read(path, request);
}

std::string frameStem(const std::string& path) {
  const FrameFileType* type = typeByExtension(path);
  return type ? path.substr(0, path.size() - std::strlen(type->extension)) : path;
}

}  // namespace ssao
