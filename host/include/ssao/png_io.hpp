#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ssao {

// 8-bit grayscale PNG preview of values in [0, 1] (clamped; non-finite -> 0), written to a
// temporary file renamed into place, so a failed write leaves nothing behind.
void writeGrayPng(const std::string& path, int width, int height, const std::vector<float>& values);

// 8-bit RGB PNG from 3 bytes per pixel (row 0 = top), written the same way.
void writeRgbPng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb);

}  // namespace ssao
