#pragma once
#include <filesystem>
#include <string>

namespace ssao::testing {

// The whole file as bytes; empty when it cannot be read.
std::string readBytes(const std::filesystem::path& path);

// Replaces the file with `bytes`; a (fatal) test failure when it cannot be written.
void writeBytes(const std::filesystem::path& path, const std::string& bytes);

}  // namespace ssao::testing
