#pragma once
#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "ssao/camera.hpp"
#include "ssao/export.hpp"
#include "ssao/gbuffer.hpp"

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

// What the camera lookup looks at besides the options, as plain data: the input (its path for
// messages, its stem for the camera files beside it) and what the image says about its camera.
struct CameraClues {
  std::string input_path;
  std::string stem;  // the input path without its file type's extension (frameStem)
  std::string note;  // the image's Note: free text, or camera JSON
  // As GBuffer's: OpenEXR's conventions for the camera and NDC spaces.
  std::optional<glm::mat4> world_to_camera;
  std::optional<glm::mat4> world_to_ndc;
};

// The clues of an input read into `gbuffer`: frameStem(input_path), and its note and matrices.
CameraClues cameraClues(const std::string& input_path, const GBuffer& gbuffer);

// The camera file resolveCamera reads for these options and this input (--camera, else IN.json
// or IN.camera.json beside the input unless --fov-x is given); empty when it reads none. It is
// an input of the run, like the EXR.
std::string cameraFileFor(const CameraOptions& options, const std::string& input_path);

// The first found of: --camera, --fov-x, STEM.json / STEM.camera.json beside the input, the
// camera JSON in the image's note (the EXR Note attribute), the worldToCamera/worldToNDC
// matrices. None found -> ssao::Error naming the options that would provide one.
ResolvedCamera resolveCamera(const CameraOptions& options, const CameraClues& clues);
// The same for an input read into `gbuffer`: resolveCamera(options, cameraClues(...)).
ResolvedCamera resolveCamera(const CameraOptions& options, const std::string& input_path,
                             const GBuffer& gbuffer);

}  // namespace ssao
SSAO_PUBLIC_END
