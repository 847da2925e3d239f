#include "ssao/camera.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "io/json_number.hpp"
#include "io/json_parse.hpp"
#include "ssao/error.hpp"

namespace ssao {
namespace {

using nlohmann::json;

// A camera-to-world matrix whose 3x3 part is further than this from a rotation is rejected:
// the kernels rotate normals with its transpose, which is only right for a rotation.
constexpr double kOrthonormalTolerance = 1e-3;

[[noreturn]] void fail(const std::string& what) {
  throw Error("camera JSON: " + what);
}

std::string quoted(const char* key) {
  return std::string("\"") + key + "\"";
}

// Values are used as floats: one past FLT_MAX would become infinite.
void checkFloatRange(const std::string& key, const json& value) {
  if (!std::isfinite(static_cast<float>(value.get<double>())))
    fail(quoted(key.c_str()) + " is out of range (" + value.dump() + "; the largest is 3.4e38)");
}

// The value of a finite numeric field; `fallback` when it is absent and not required.
double numberField(const json& object, const char* key, bool required, double fallback,
                   const char* expectation) {
  const auto it = object.find(key);
  if (it == object.end()) {
    if (required) fail(quoted(key) + " is required (" + expectation + ")");
    return fallback;
  }
  if (!it->is_number() || !std::isfinite(it->get<double>())) {
    fail(quoted(key) + " must be " + expectation);
  }
  checkFloatRange(key, *it);
  return it->get<double>();
}

Camera::Projection projectionField(const json& object) {
  const auto it = object.find("projection");
  if (it == object.end()) return Camera::Projection::Perspective;
  if (it->is_string() && *it == "perspective") return Camera::Projection::Perspective;
  if (it->is_string() && *it == "orthographic") return Camera::Projection::Orthographic;
  fail("\"projection\" must be \"perspective\" or \"orthographic\"");
}

// JSON rows are rows of the matrix; glm indexes [column][row].
glm::mat4 matrixField(const json& object) {
  const auto it = object.find("cam_to_world");
  if (it == object.end()) fail("\"cam_to_world\" is required (4 rows of 4 numbers)");
  if (!it->is_array() || it->size() != 4) fail("\"cam_to_world\" must be 4 rows of 4 numbers");
  glm::mat4 m(1.0f);
  for (int row = 0; row < 4; ++row) {
    const json& r = (*it)[row];
    if (!r.is_array() || r.size() != 4) fail("\"cam_to_world\" must be 4 rows of 4 numbers");
    for (int col = 0; col < 4; ++col) {
      if (!r[col].is_number() || !std::isfinite(r[col].get<double>())) {
        fail("\"cam_to_world\" must be 4 rows of 4 finite numbers");
      }
      checkFloatRange("cam_to_world[" + std::to_string(row) + "][" + std::to_string(col) + "]",
                      r[col]);
      m[col][row] = r[col].get<float>();
    }
  }
  return m;
}

void checkRigid(const glm::mat4& m) {
  const float last_row_error =
      std::fabs(m[0][3]) + std::fabs(m[1][3]) + std::fabs(m[2][3]) + std::fabs(m[3][3] - 1.0f);
  if (last_row_error > kOrthonormalTolerance) {
    fail("\"cam_to_world\" last row must be [0, 0, 0, 1]");
  }
  const glm::mat3 r(m);
  const glm::mat3 gram = glm::transpose(r) * r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (std::fabs(gram[i][j] - (i == j ? 1.0f : 0.0f)) > kOrthonormalTolerance) {
        fail("\"cam_to_world\" rotation part must be orthonormal (no scale or shear)");
      }
    }
  }
  // A mirrored camera most often means a +Z-forward (OpenEXR/RenderMan) matrix was pasted.
  if (glm::determinant(r) < 0.0f) {
    fail("\"cam_to_world\" is a reflection: the camera must look down -Z with +Y up");
  }
}

std::string numberText(float value) {
  return json(shortestDouble(value)).dump();
}

}  // namespace

Camera cameraFromJson(const std::string& text) {
  json object;
  try {
    object = parseJson(text);
  } catch (const Error& e) {
    fail(e.what());
  }
  if (!object.is_object()) fail("must be an object");

  Camera camera;
  camera.projection = projectionField(object);
  const bool perspective = camera.projection == Camera::Projection::Perspective;
  // Ranges are checked on the floats the camera keeps: 179.999999999 is 180 as a float, 1e-50
  // is 0.
  const auto floatField = [&](const char* key, bool required, float fallback,
                              const char* expectation) {
    return static_cast<float>(numberField(object, key, required, fallback, expectation));
  };
  const float fov = floatField("fov_x_deg", perspective, camera.fov_x_deg, "a number in (0, 180)");
  if (!(fov > 0.0f && fov < 180.0f)) fail("\"fov_x_deg\" must be a number in (0, 180)");
  camera.fov_x_deg = fov;
  if (!perspective) {
    const float width = floatField("ortho_width", true, 0.0f, "a number > 0");
    if (!(width > 0.0f)) fail("\"ortho_width\" must be a number > 0");
    camera.ortho_width = width;
  }
  camera.cam_to_world = matrixField(object);
  checkRigid(camera.cam_to_world);

  const float near_clip = floatField("near", false, camera.near_clip, "a number > 0");
  if (!(near_clip > 0.0f)) fail("\"near\" must be a number > 0");
  const float far_clip =
      floatField("far", false, camera.far_clip, "a number greater than \"near\"");
  if (!(far_clip > near_clip)) fail("\"far\" must be a number greater than \"near\"");
  camera.near_clip = near_clip;
  camera.far_clip = far_clip;
  return camera;
}

// Written by hand rather than with json::dump(2) so each matrix row stays on one line.
std::string cameraToJson(const Camera& camera) {
  std::ostringstream out;
  out << "{\n";
  if (camera.projection == Camera::Projection::Orthographic) {
    out << "  \"projection\": \"orthographic\",\n";
    out << "  \"ortho_width\": " << numberText(camera.ortho_width) << ",\n";
  } else {
    out << "  \"projection\": \"perspective\",\n";
    out << "  \"fov_x_deg\": " << numberText(camera.fov_x_deg) << ",\n";
  }
  out << "  \"cam_to_world\": [\n";
  for (int row = 0; row < 4; ++row) {
    out << "    [";
    for (int col = 0; col < 4; ++col) {
      out << numberText(camera.cam_to_world[col][row]) << (col < 3 ? ", " : "");
    }
    out << (row < 3 ? "],\n" : "]\n");
  }
  out << "  ],\n";
  out << "  \"near\": " << numberText(camera.near_clip) << ",\n";
  out << "  \"far\": " << numberText(camera.far_clip) << "\n";
  out << "}\n";
  return out.str();
}

// The transpose is the inverse because cam_to_world's rotation is orthonormal (checked when
// it comes from JSON or EXR attributes).
glm::mat3 worldToCameraRotation(const Camera& camera) {
  return glm::transpose(glm::mat3(camera.cam_to_world));
}

glm::vec2 screenScale(const Camera& camera, int width, int height) {
  if (width <= 0 || height <= 0) throw Error("screenScale: image size must be positive");
  const float aspect = static_cast<float>(height) / static_cast<float>(width);
  const float half_x = camera.projection == Camera::Projection::Orthographic
                           ? 0.5f * camera.ortho_width
                           : std::tan(glm::radians(camera.fov_x_deg) * 0.5f);
  return {half_x, half_x * aspect};
}

}  // namespace ssao
