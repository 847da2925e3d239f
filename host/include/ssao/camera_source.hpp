#pragma once
#include <optional>
#include <string>

#include "ssao/camera.hpp"
#include "ssao/export.hpp"
#include "ssao/exr_io.hpp"

SSAO_PUBLIC_BEGIN
namespace ssao {

struct CameraOptions {
  std::string camera_file;     // --camera FILE.json
  std::optional<float> fov_x;  // --fov-x DEG (depth-only use: identity camera rotation)
};

struct ResolvedCamera {
  Camera camera;
  std::string source;         // e.g. "--camera scene.json", "IN.json", "EXR Note attribute"
  bool has_rotation = false;  // false for --fov-x: world-space normals cannot be rotated
  std::string file;           // the camera file read; empty when none was
};

// The camera file resolveCamera reads for these options and this input (--camera, else IN.json
// or IN.camera.json beside the input unless --fov-x is given); empty when it reads none. It is
// an input of the run, like the EXR.
std::string cameraFileFor(const CameraOptions& options, const std::string& input_path);

// The first found of: --camera, --fov-x, IN.json / IN.camera.json beside the input (IN is the
// path without ".exr"), the JSON in the EXR Note attribute, the worldToCamera/worldToNDC
// attributes. None found -> ssao::Error naming the options that would provide one.
ResolvedCamera resolveCamera(const CameraOptions& options, const std::string& input_path,
                             const GBuffer& gbuffer);

}  // namespace ssao
SSAO_PUBLIC_END
