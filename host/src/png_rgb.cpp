#include "ssao/png_rgb.hpp"

#include <png.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "ssao/error.hpp"

namespace ssao {
namespace {

constexpr size_t kMessageSize = 256;

// libpng must not return from its error callback: keep the message and jump back to the
// setjmp in encodeRgb().
void onPngError(png_structp png, png_const_charp message) {
  auto* buffer = static_cast<char*>(png_get_error_ptr(png));
  std::snprintf(buffer, kMessageSize, "%s", message);
  png_longjmp(png, 1);
}

// Warnings are not failures and must not reach stderr of a command-line tool.
void onPngWarning(png_structp, png_const_charp) {}

// Because libpng reports errors with longjmp, this function holds only trivially
// destructible locals, and none that change between setjmp and a jump are read afterwards.
bool encodeRgb(std::FILE* file, int width, int height, const unsigned char* pixels, char* message) {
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
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, pixels + size_t(y) * size_t(width) * 3);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

std::string temporaryPath(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

// Writes the whole file; returns an empty string or the reason it failed.
std::string writeFile(const std::string& file_path, int width, int height,
                      const std::vector<uint8_t>& rgb) {
  std::FILE* file = std::fopen(file_path.c_str(), "wb");
  if (file == nullptr) return std::strerror(errno);
  char message[kMessageSize] = "";
  const bool encoded = encodeRgb(file, width, height, rgb.data(), message);
  // Buffered write errors (a full disk) only show when the file is closed.
  const bool closed = std::fclose(file) == 0;
  if (!encoded) return message;
  if (!closed) return std::strerror(errno);
  return "";
}

}  // namespace

void writeRgbPng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb) {
  const std::string prefix = "cannot write PNG '" + path + "': ";
  if (width <= 0 || height <= 0) throw Error(prefix + "image size must be positive");
  if (rgb.size() != size_t(width) * size_t(height) * 3) {
    throw Error(prefix + std::to_string(rgb.size()) + " bytes for a " + std::to_string(width) +
                "x" + std::to_string(height) + " RGB image");
  }
  const std::string temporary = temporaryPath(path);
  std::string failure = writeFile(temporary, width, height, rgb);
  if (failure.empty() && std::rename(temporary.c_str(), path.c_str()) != 0) {
    failure = std::strerror(errno);
  }
  if (!failure.empty()) {
    std::remove(temporary.c_str());
    throw Error(prefix + failure);
  }
}

}  // namespace ssao
