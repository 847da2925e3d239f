#pragma once
#include <string>

namespace ssao {

// Source of cl/<name>.cl with its cl/*.h includes inlined, embedded at build time
// (cmake/EmbedKernels.cmake). Throws std::invalid_argument for an unknown name.
const char* embeddedKernelSource(const std::string& name);

}  // namespace ssao
