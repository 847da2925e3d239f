#pragma once
#include <string>
#include <vector>

namespace ssao {

// 8-bit grayscale PNG preview of values in [0, 1] (clamped; non-finite -> 0), written to a
// temporary file renamed into place, so a failed write leaves nothing behind.
void writeGrayPng(const std::string& path, int width, int height, const std::vector<float>& values);

}  // namespace ssao
