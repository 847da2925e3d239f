#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "ssao/export.hpp"

SSAO_PUBLIC_BEGIN
namespace ssao {

// 8-bit grayscale PNG preview of values in [0, 1] (clamped; non-finite -> 0), written to a
// temporary file renamed into place, so a failed write leaves nothing behind.
void writeGrayPng(const std::string& path, int width, int height, const std::vector<float>& values);

// 8-bit RGB PNG from 3 bytes per pixel (row 0 = top), written the same way.
void writeRgbPng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb);

// True when `path` is a whole PNG of that size: its signature and header, and the end chunk
// (a file cut short, or any other file, is not).
bool isCompletePng(const std::string& path, int width, int height);

}  // namespace ssao
SSAO_PUBLIC_END
