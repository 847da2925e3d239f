// cameraFromJson on arbitrary bytes: a camera or ssao::Error, and what it accepts is a valid
// camera that survives a round trip through cameraToJson.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "ssao/camera.hpp"
#include "ssao/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ssao;
  Camera camera;
  try {
    camera = cameraFromJson(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const Error&) {
    return 0;
  }
  fuzz::checkCamera(camera);
  Camera again;
  fuzz::mustSucceed("reading cameraToJson's output",
                    [&] { again = cameraFromJson(cameraToJson(camera)); });
  fuzz::require(again.projection == camera.projection &&
                    again.cam_to_world == camera.cam_to_world &&
                    again.near_clip == camera.near_clip && again.far_clip == camera.far_clip,
                "cameraToJson round trip");
  return 0;
}
