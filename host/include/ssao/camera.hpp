#pragma once
#include <glm/glm.hpp>
#include <string>

#include "ssao/export.hpp"

SSAO_PUBLIC_BEGIN
namespace ssao {

// The space a renderer wrote its normals in: world (Blender) or camera.
enum class NormalSpace { World, Camera };
// "world", "camera"; another name throws ssao::Error naming `what` (the option or setting it
// came from) and the names it takes, as parseReal does.
NormalSpace normalSpaceNamed(const std::string& name, const std::string& what);

// How depth is written: planar view depth in world units (Linear), or a projection's hardware
// depth with the camera's near and far planes, 0 at near and 1 at far (ZeroToOne) or 1 at near
// and 0 at far (ReversedZ); the far value is sky.
enum class DepthEncoding { Linear, ZeroToOne, ReversedZ };
// "linear", "zero_to_one", "reversed_z"; another name throws as normalSpaceNamed does.
DepthEncoding depthEncodingNamed(const std::string& name, const std::string& what);

// The camera of a G-buffer, in Blender's convention: camera space looks down -Z with +Y up,
// cam_to_world maps camera space to world space. Width and height come from the image.
struct Camera {
  enum class Projection { Perspective, Orthographic };
  Projection projection = Projection::Perspective;
  float fov_x_deg = 60.0f;   // horizontal field of view (perspective)
  float ortho_width = 0.0f;  // horizontal extent in world units (orthographic)
  glm::mat4 cam_to_world{1.0f};
  float near_clip = 0.05f;
  float far_clip = 1000.0f;
};

// The camera JSON of the CLI contract:
//   {"fov_x_deg": 60, "cam_to_world": [[r00,r01,r02,tx],[..],[..],[0,0,0,1]],
//    "near": 0.05, "far": 200}
// plus, for orthographic cameras, "projection": "orthographic" and "ortho_width".
// Unknown keys are ignored; a missing or malformed field throws ssao::Error naming it.
Camera cameraFromJson(const std::string& text);
std::string cameraToJson(const Camera& camera);

// Rotation part that takes world-space directions into camera space.
glm::mat3 worldToCameraRotation(const Camera& camera);

// The per-axis scale the kernels use to map pixels to view space: (tan(fov_x/2), tan(fov_y/2))
// for perspective, half extents in world units for orthographic. Square pixels.
glm::vec2 screenScale(const Camera& camera, int width, int height);

}  // namespace ssao
SSAO_PUBLIC_END
