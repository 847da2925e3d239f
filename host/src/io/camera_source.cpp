#include "ssao/camera_source.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "ssao/error.hpp"
#include "ssao/frame_io.hpp"

namespace ssao {
namespace {

constexpr float kRigidTolerance = 1e-3f;

std::string withoutCameraJsonPrefix(const std::string& message) {
  const std::string prefix = "camera JSON: ";
  return message.compare(0, prefix.size(), prefix) == 0 ? message.substr(prefix.size()) : message;
}

// A camera file that exists but cannot be used is an error, never a reason to look further:
// the user put it there on purpose.
Camera cameraFromFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read camera file '" + path + "': " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error("cannot read camera file '" + path + "'");
  try {
    return cameraFromJson(text.str());
  } catch (const Error& e) {
    throw Error("camera file '" + path + "': " + withoutCameraJsonPrefix(e.what()));
  }
}

ResolvedCamera fromFovOption(float fov_x_deg) {
  if (!(fov_x_deg > 0.0f && fov_x_deg < 180.0f)) throw Error("--fov-x must be in (0, 180)");
  ResolvedCamera resolved;
  resolved.camera.fov_x_deg = fov_x_deg;
  resolved.source = "--fov-x";
  resolved.has_rotation = false;
  return resolved;
}

// STEM.json then STEM.camera.json.
std::vector<std::string> besideCandidates(const std::string& stem) {
  return {stem + ".json", stem + ".camera.json"};
}

bool fileExists(const std::string& path) {
  std::error_code ignored;
  return std::filesystem::exists(path, ignored);
}

// The Note attribute is free text; only JSON that is a valid camera counts. A Note that names
// "cam_to_world" is meant as the camera, though: an error in it is an error, not a reason to
// look further.
std::optional<Camera> cameraFromNote(const std::string& note, const std::string& input_path) {
  if (note.empty()) return std::nullopt;
  try {
    return cameraFromJson(note);
  } catch (const Error& e) {
    if (note.find("\"cam_to_world\"") == std::string::npos) return std::nullopt;
    throw Error("EXR Note attribute of '" + input_path + "': " + withoutCameraJsonPrefix(e.what()));
  }
}

bool isRigid(const glm::mat4& m) {
  const glm::mat3 r(m);
  const glm::mat3 gram = glm::transpose(r) * r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (std::fabs(gram[i][j] - (i == j ? 1.0f : 0.0f)) > kRigidTolerance) return false;
    }
    if (std::fabs(m[i][3]) > kRigidTolerance) return false;
  }
  return std::fabs(m[3][3] - 1.0f) <= kRigidTolerance && glm::determinant(r) > 0.0f;
}

// OpenEXR's camera space (same as RenderMan's) looks down +Z with +Y up and is left-handed;
// ours (Blender's) looks down -Z. Negating camera Z converts one into the other.
glm::mat4 flipCameraZ(const glm::mat4& exr_world_to_camera) {
  glm::mat4 flip(1.0f);
  flip[2][2] = -1.0f;
  return flip * exr_world_to_camera;
}

// worldToNDC maps world points to NDC, (0,0) the top-left and (1,1) the bottom-right corner
// of the display window, after the divide by w. In OpenEXR camera space a centred
// perspective camera gives x_ndc = 0.5 + 0.5 * x / (z * tan(fov_x / 2)), i.e. homogeneous
// x' = k * (0.5 / tan * x + 0.5 * z), w' = k * z; an orthographic one gives
// x' = k * (x / width + 0.5), w' = k. Assumes the display window is the data window.
void projectionFromNdc(const glm::mat4& exr_world_to_camera, const glm::mat4& world_to_ndc,
                       Camera& camera) {
  const glm::mat4 camera_to_ndc = world_to_ndc * glm::inverse(exr_world_to_camera);
  const float x_scale = camera_to_ndc[0][0];   // coefficient of camera x in x'
  const float w_from_z = camera_to_ndc[2][3];  // coefficient of camera z in w'
  const float w_constant = camera_to_ndc[3][3];
  const char* bad =
      "EXR worldToNDC attribute is not a centred perspective or orthographic "
      "projection: pass --camera FILE.json";
  if (std::fabs(w_from_z) > std::fabs(w_constant)) {
    const float tan_half = 0.5f * w_from_z / x_scale;
    if (!(tan_half > 0.0f) || !std::isfinite(tan_half)) throw Error(bad);
    camera.projection = Camera::Projection::Perspective;
    camera.fov_x_deg = glm::degrees(2.0f * std::atan(tan_half));
  } else {
    const float width = w_constant / x_scale;
    if (!(width > 0.0f) || !std::isfinite(width)) throw Error(bad);
    camera.projection = Camera::Projection::Orthographic;
    camera.ortho_width = width;
  }
}

ResolvedCamera fromExrAttributes(const CameraClues& clues) {
  const glm::mat4 world_to_camera = flipCameraZ(*clues.world_to_camera);
  if (!isRigid(world_to_camera)) {
    throw Error("EXR '" + clues.input_path +
                "' worldToCamera attribute is not a rotation and translation: pass --camera "
                "FILE.json");
  }
  if (!clues.world_to_ndc) {
    throw Error("EXR '" + clues.input_path +
                "' has a worldToCamera attribute but no worldToNDC for the field of view: pass "
                "--camera FILE.json, or --fov-x DEG for depth-only use");
  }
  ResolvedCamera resolved;
  resolved.camera.cam_to_world = glm::inverse(world_to_camera);
  projectionFromNdc(*clues.world_to_camera, *clues.world_to_ndc, resolved.camera);
  resolved.source = "EXR worldToCamera/worldToNDC attributes";
  resolved.has_rotation = true;
  return resolved;
}

// --camera, else the first of STEM.json and STEM.camera.json that exists unless --fov-x is
// given, else "".
std::string cameraFileBeside(const CameraOptions& options, const std::string& stem) {
  if (!options.camera_file.empty()) return options.camera_file;
  if (options.fov_x) return "";
  for (const std::string& candidate : besideCandidates(stem)) {
    if (fileExists(candidate)) return candidate;
  }
  return "";
}

}  // namespace

std::string cameraFileFor(const CameraOptions& options, const std::string& input_path) {
  return cameraFileBeside(options, frameStem(input_path));
}

CameraClues cameraClues(const std::string& input_path, const GBuffer& gbuffer) {
  return {input_path, frameStem(input_path), gbuffer.note, gbuffer.world_to_camera,
          gbuffer.world_to_ndc};
}

ResolvedCamera resolveCamera(const CameraOptions& options, const CameraClues& clues) {
  const std::string file = cameraFileBeside(options, clues.stem);
  if (!options.camera_file.empty()) {
    return {cameraFromFile(file), "--camera " + file, true, file};
  }
  if (options.fov_x) return fromFovOption(*options.fov_x);
  if (!file.empty()) return {cameraFromFile(file), file, true, file};
  const std::vector<std::string> beside = besideCandidates(clues.stem);
  if (auto camera = cameraFromNote(clues.note, clues.input_path))
    return {*camera, "EXR Note attribute", true, ""};
  if (clues.world_to_camera) return fromExrAttributes(clues);
  throw Error("no camera: pass --camera FILE.json or --fov-x DEG, or put " +
              std::filesystem::path(beside.front()).filename().string() + " beside the input");
}

ResolvedCamera resolveCamera(const CameraOptions& options, const std::string& input_path,
                             const GBuffer& gbuffer) {
  return resolveCamera(options, cameraClues(input_path, gbuffer));
}

}  // namespace ssao
