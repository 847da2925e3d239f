// The render command's input path on arbitrary bytes as an EXR file: readGBuffer, then the
// camera from the file alone (its Note attribute, its worldToCamera/worldToNDC attributes).
// ssao::Error is the expected failure; a G-buffer or camera it returns must be usable.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "fuzz_check.hpp"
#include "ssao/camera_source.hpp"
#include "ssao/error.hpp"
#include "ssao/exr_io.hpp"

namespace {

// One file per process in its own directory, so that no IN.json lies beside it.
std::string directory, input;

void removeDirectory() {
  std::error_code ignored;
  std::filesystem::remove_all(directory, ignored);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::string tmp = (std::filesystem::temp_directory_path() / "ssao-fuzz-XXXXXX").string();
  if (::mkdtemp(tmp.data()) == nullptr) {
    std::perror("mkdtemp");
    std::abort();
  }
  directory = tmp;
  input = directory + "/input.exr";
  std::atexit(removeDirectory);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ssao;
  std::FILE* file = std::fopen(input.c_str(), "wb");
  ssao::fuzz::require(file != nullptr, "the input file can be written");
  const bool written = std::fwrite(data, 1, size, file) == size;
  ssao::fuzz::require(std::fclose(file) == 0 && written, "the input file is written");

  GBuffer gbuffer;
  try {
    gbuffer = readGBuffer(input, ChannelRequest{});
  } catch (const Error&) {
    return 0;
  }
  const size_t pixels = size_t(gbuffer.width) * size_t(gbuffer.height);
  fuzz::require(gbuffer.width > 0 && gbuffer.height > 0, "positive image size");
  fuzz::require(gbuffer.depth.size() == pixels, "one depth per pixel");
  fuzz::require(gbuffer.normals.empty() || gbuffer.normals.size() == pixels,
                "no normals or one per pixel");
  try {
    const ResolvedCamera resolved = resolveCamera(CameraOptions{}, input, gbuffer);
    fuzz::checkCamera(resolved.camera);
  } catch (const Error&) {
  }
  return 0;
}
