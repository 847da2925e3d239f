#include "ssao/png_io.hpp"

#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "io/temporary_file.hpp"
#include "ssao/error.hpp"

namespace ssao {
namespace {

constexpr size_t kMessageSize = 256;

unsigned char toByte(float value) {
  if (!std::isfinite(value)) return 0;
  const float clamped = value < 0.0f ? 0.0f : (value > 1.0f ? 1.0f : value);
  return static_cast<unsigned char>(std::lround(clamped * 255.0f));
}

// libpng must not return from its error callback: keep the message and jump back to the
// setjmp in encode().
void onPngError(png_structp png, png_const_charp message) {
  auto* buffer = static_cast<char*>(png_get_error_ptr(png));
  std::snprintf(buffer, kMessageSize, "%s", message);
  png_longjmp(png, 1);
}

// Warnings are not failures and must not reach stderr of a command-line tool.
void onPngWarning(png_structp, png_const_charp) {}

// Because libpng reports errors with longjmp, this function holds only trivially
// destructible locals, and none that change between setjmp and a jump are read afterwards.
bool encode(std::FILE* file, int width, int height, int channels, const unsigned char* pixels,
            char* message) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, message, onPngError, onPngWarning);
  if (png == nullptr) {
    std::snprintf(message, kMessageSize, "cannot initialise libpng");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(message, kMessageSize, "cannot initialise libpng");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8,
               channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y)
    png_write_row(png, pixels + size_t(y) * size_t(width) * size_t(channels));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// 8 bits per channel, `channels` (1: gray, 3: RGB) bytes per pixel, via a temporary file.
void writePng(const std::string& path, int width, int height, int channels,
              const std::vector<unsigned char>& pixels) {
  const std::string prefix = "cannot write PNG '" + path + "': ";
  if (width <= 0 || height <= 0) throw Error(prefix + "image size must be positive");
  if (pixels.size() != size_t(width) * size_t(height) * size_t(channels)) {
    throw Error(prefix + std::to_string(pixels.size()) + " values for a " + std::to_string(width) +
                "x" + std::to_string(height) + " image");
  }
  try {
    TemporaryFile temporary(path);
    std::FILE* file = ::fdopen(temporary.releaseFd(), "wb");
    if (file == nullptr) throw Error(std::strerror(errno));
    char message[kMessageSize] = "";
    const bool encoded = encode(file, width, height, channels, pixels.data(), message);
    // Buffered write errors (a full disk) only show when the file is closed.
    const bool closed = std::fclose(file) == 0;
    if (!encoded) throw Error(message);
    if (!closed) throw Error(std::strerror(errno));
    temporary.commit();
  } catch (const Error& e) {
    throw Error(prefix + e.what());
  }
}

}  // namespace

void writeGrayPng(const std::string& path, int width, int height,
                  const std::vector<float>& values) {
  std::vector<unsigned char> pixels(values.size());
  for (size_t i = 0; i < values.size(); ++i) pixels[i] = toByte(values[i]);
  if (values.size() != size_t(std::max(width, 0)) * size_t(std::max(height, 0)))
    pixels.push_back(0);  // a size mismatch: let writePng report it
  writePng(path, width, height, 1, pixels);
}

bool isCompletePng(const std::string& path, int width, int height) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return false;
  // The signature, then IHDR (length 13) with the size, big-endian; the file ends with IEND.
  unsigned char head[24], tail[12];
  const bool read = std::fread(head, 1, sizeof head, file) == sizeof head &&
                    std::fseek(file, -long(sizeof tail), SEEK_END) == 0 &&
                    std::fread(tail, 1, sizeof tail, file) == sizeof tail;
  std::fclose(file);
  const auto big_endian = [](const unsigned char* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
  };
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static const unsigned char kEnd[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  return read && std::memcmp(head, kSignature, 8) == 0 && std::memcmp(head + 12, "IHDR", 4) == 0 &&
         big_endian(head + 16) == uint32_t(width) && big_endian(head + 20) == uint32_t(height) &&
         std::memcmp(tail, kEnd, sizeof kEnd) == 0;
}

void writeRgbPng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb) {
  writePng(path, width, height, 3, rgb);
}

}  // namespace ssao
