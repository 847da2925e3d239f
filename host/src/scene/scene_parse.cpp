// Scene JSON -> ssao::Scene. The format is described in data/scenes/README.md.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "io/json_parse.hpp"
#include "scene/mesh_file.hpp"
#include "scene/meshes.hpp"
#include "scene/scene.hpp"
#include "ssao/effect.hpp"
#include "ssao/error.hpp"

namespace ssao {
namespace {

using nlohmann::json;

// Ids are written to a FLOAT channel, which holds every integer below 2^24 exactly.
constexpr double kMaxId = 16777215.0;
// Quads per side of a terrain's meshes: 2048 is 8.4 M triangles, about 1 GB with Embree's BVH
// (4096 took 3.8 GB before Embree ran out of memory).
constexpr int kMaxTessellation = 2048;
// The sines of a terrain's height, each evaluated at every vertex of both meshes and at every
// ground-truth hit.
constexpr size_t kMaxSines = 32;

// A JSON object and where it sits in the file, for messages such as
// `primitives[2] (box): "size" must be 3 numbers in (0, 1e6]`.
struct Node {
  const json& object;
  std::string where;
};

[[noreturn]] void fail(const Node& node, const std::string& what) {
  throw Error(node.where.empty() ? what : node.where + ": " + what);
}

std::string quoted(const char* key) {
  return std::string("\"") + key + "\"";
}

const json* find(const Node& node, const char* key) {
  const auto it = node.object.find(key);
  return it == node.object.end() ? nullptr : &*it;
}

bool isFinite(const json& value) {
  return value.is_number() && std::isfinite(value.get<double>());
}

using Check = std::function<bool(double)>;

// Lengths, coordinates and angles are used as floats; far beyond any scene, a number is refused
// with its range, before it turns into infinity.
constexpr double kMaxMagnitude = 1e6;

bool bounded(double v) {
  return std::fabs(v) <= kMaxMagnitude;
}
// Positive as the float it becomes: 1e-50 is 0 as a float.
bool positive(double v) {
  return static_cast<float>(v) > 0.0f && v <= kMaxMagnitude;
}

// A finite number satisfying `ok`; `fallback` when absent and not required (no fallback).
double number(const Node& node, const char* key, const char* expectation,
              std::optional<double> fallback = std::nullopt, const Check& ok = bounded) {
  const json* value = find(node, key);
  if (value == nullptr) {
    if (!fallback) fail(node, quoted(key) + " is required (" + expectation + ")");
    return *fallback;
  }
  if (!isFinite(*value) || !ok(value->get<double>()))
    fail(node, quoted(key) + " must be " + expectation);
  return value->get<double>();
}

int integer(const Node& node, const char* key, const char* expectation, double lo, double hi,
            std::optional<int> fallback = std::nullopt) {
  const json* value = find(node, key);
  if (value == nullptr && fallback) return *fallback;
  const double v = number(node, key, expectation, std::nullopt, [](double) { return true; });
  if (v != std::floor(v) || v < lo || v > hi) fail(node, quoted(key) + " must be " + expectation);
  return static_cast<int>(v);
}

// An array of `n` finite numbers, each satisfying `ok`.
std::vector<double> numbers(const Node& node, const char* key, size_t n, const char* expectation,
                            std::optional<std::vector<double>> fallback = std::nullopt,
                            const Check& ok = bounded) {
  const json* value = find(node, key);
  if (value == nullptr) {
    if (!fallback) fail(node, quoted(key) + " is required (" + expectation + ")");
    return *fallback;
  }
  if (!value->is_array() || value->size() != n) fail(node, quoted(key) + " must be " + expectation);
  std::vector<double> out;
  for (const json& v : *value) {
    if (!isFinite(v) || !ok(v.get<double>())) fail(node, quoted(key) + " must be " + expectation);
    out.push_back(v.get<double>());
  }
  return out;
}

glm::vec3 vec3(const Node& node, const char* key,
               std::optional<glm::vec3> fallback = std::nullopt) {
  std::optional<std::vector<double>> fb;
  if (fallback) fb = std::vector<double>{fallback->x, fallback->y, fallback->z};
  const auto v = numbers(node, key, 3, "3 numbers in [-1e6, 1e6]", fb);
  return glm::vec3(v[0], v[1], v[2]);
}

glm::vec3 direction(const Node& node, const char* key,
                    std::optional<glm::vec3> fallback = std::nullopt) {
  const glm::vec3 v = vec3(node, key, fallback);
  // Checked in double: a tiny but representable vector normalises fine in float too.
  if (!(glm::length(glm::dvec3(v)) > 1e-12)) fail(node, quoted(key) + " must not be zero");
  return glm::normalize(v);
}

const json& objectField(const Node& node, const char* key, const char* expectation) {
  const json* value = find(node, key);
  if (value == nullptr) fail(node, quoted(key) + " is required (" + expectation + ")");
  if (!value->is_object()) fail(node, quoted(key) + " must be " + expectation);
  return *value;
}

// Blender's lookAt convention: the camera looks down its -Z, its +Y leans towards `up`.
glm::mat4 lookAtMatrix(const Node& node, const glm::vec3& eye, const glm::vec3& target,
                       const glm::vec3& up) {
  if (!(glm::length(eye - target) > 0.0f)) fail(node, "\"target\" must differ from \"position\"");
  const glm::vec3 back = glm::normalize(eye - target);
  const glm::vec3 side = glm::cross(up, back);
  if (!(glm::length(side) > 1e-6f)) fail(node, "\"up\" must not be parallel to the view direction");
  const glm::vec3 right = glm::normalize(side);
  const glm::vec3 cam_up = glm::cross(back, right);
  return glm::mat4(glm::vec4(right, 0), glm::vec4(cam_up, 0), glm::vec4(back, 0),
                   glm::vec4(eye, 1));
}

void parseCamera(const Node& root, Scene& scene) {
  const Node node{objectField(root, "camera", "an object"), "camera"};
  json camera_json = node.object;
  if (find(node, "cam_to_world") == nullptr) {
    const glm::vec3 eye = vec3(node, "position");
    const glm::vec3 target = vec3(node, "target");
    const glm::vec3 up = direction(node, "up", glm::vec3(0, 1, 0));
    const glm::mat4 m = lookAtMatrix(node, eye, target, up);
    json rows = json::array();
    for (int row = 0; row < 4; ++row) rows.push_back({m[0][row], m[1][row], m[2][row], m[3][row]});
    camera_json["cam_to_world"] = rows;
  }
  // The camera contract's own parser validates fov, clip range, projection and the matrix.
  try {
    scene.camera = cameraFromJson(camera_json.dump());
  } catch (const Error& e) {
    const std::string message = e.what();
    const std::string tag = "camera JSON: ";
    fail(node, message.rfind(tag, 0) == 0 ? message.substr(tag.size()) : message);
  }
  const std::string side = "an integer in [1, " + std::to_string(kMaxImageSide) + "]";
  scene.width = integer(node, "width", side.c_str(), 1, kMaxImageSide, scene.width);
  scene.height = integer(node, "height", side.c_str(), 1, kMaxImageSide, scene.height);
}

int primitiveId(const Node& node, int index) {
  return integer(node, "id", "an integer in [0, 16777215]", 0, kMaxId, index);
}

ScenePlane parsePlane(const Node& node, int index) {
  ScenePlane plane;
  plane.id = primitiveId(node, index);
  plane.point = vec3(node, "point");
  plane.normal = direction(node, "normal");
  if (find(node, "size") != nullptr) {
    const auto size = numbers(node, "size", 2, "2 numbers in (0, 1e6]", std::nullopt, positive);
    plane.size = glm::vec2(size[0], size[1]);
  }
  // The tangent is projected into the plane; by default world X, or world Z for planes
  // facing along X, so that a floor's size reads [x, z] and a wall's [width, height].
  const glm::vec3 fallback =
      std::fabs(plane.normal.x) > 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  const glm::vec3 tangent = direction(node, "tangent", fallback);
  const glm::vec3 in_plane = tangent - glm::dot(tangent, plane.normal) * plane.normal;
  if (!(glm::length(in_plane) > 1e-3f)) fail(node, "\"tangent\" must not be along \"normal\"");
  plane.tangent = glm::normalize(in_plane);
  return plane;
}

SceneBox parseBox(const Node& node, int index) {
  SceneBox box;
  box.id = primitiveId(node, index);
  box.center = vec3(node, "center");
  const auto size = numbers(node, "size", 3, "3 numbers in (0, 1e6]", std::nullopt, positive);
  box.size = glm::vec3(size[0], size[1], size[2]);
  box.rotation_deg = vec3(node, "rotation_deg", glm::vec3(0.0f));
  return box;
}

SceneSphere parseSphere(const Node& node, int index) {
  SceneSphere sphere;
  sphere.id = primitiveId(node, index);
  sphere.center = vec3(node, "center");
  sphere.radius = static_cast<float>(number(node, "radius", "a number in (0, 1e6]", {}, positive));
  return sphere;
}

std::vector<TerrainWave> parseHeight(const Node& terrain) {
  std::vector<TerrainWave> waves;
  const json* height = find(terrain, "height");
  if (height == nullptr) return waves;  // flat
  if (!height->is_object()) fail(terrain, "\"height\" must be an object");
  const Node node{*height, terrain.where + ": height"};
  const json* sines = find(node, "sines");
  if (sines == nullptr) return waves;
  if (!sines->is_array()) fail(node, "\"sines\" must be an array of objects");
  if (sines->size() > kMaxSines)
    fail(node, "\"sines\" has " + std::to_string(sines->size()) + " entries; at most " +
                   std::to_string(kMaxSines) + " are allowed");
  for (size_t i = 0; i < sines->size(); ++i) {
    const Node wave_node{(*sines)[i], node.where + ".sines[" + std::to_string(i) + "]"};
    if (!wave_node.object.is_object()) fail(wave_node, "must be an object");
    TerrainWave wave;
    wave.amplitude = static_cast<float>(number(wave_node, "amplitude", "a number in [-1e6, 1e6]"));
    wave.wavelength =
        static_cast<float>(number(wave_node, "wavelength", "a number in (0, 1e6]", {}, positive));
    wave.direction_deg =
        static_cast<float>(number(wave_node, "direction_deg", "a number in [-1e6, 1e6]", 0.0));
    wave.phase_deg =
        static_cast<float>(number(wave_node, "phase_deg", "a number in [-1e6, 1e6]", 0.0));
    waves.push_back(wave);
  }
  return waves;
}

SceneTerrain parseTerrain(const Node& node, int index) {
  SceneTerrain terrain;
  terrain.id = primitiveId(node, index);
  terrain.origin = vec3(node, "origin");
  const auto size = numbers(node, "size", 2, "2 numbers in (0, 1e6]", std::nullopt, positive);
  terrain.size = glm::vec2(size[0], size[1]);
  terrain.waves = parseHeight(node);
  const std::string range = "an integer in [1, " + std::to_string(kMaxTessellation) + "]";
  terrain.tessellation =
      integer(node, "tessellation", range.c_str(), 1, kMaxTessellation, terrain.tessellation);
  const int fallback = std::max(
      terrain.tessellation, std::min(kMaxTessellation, std::max(512, 8 * terrain.tessellation)));
  const std::string truth_range =
      "an integer in [\"tessellation\", " + std::to_string(kMaxTessellation) + "]";
  terrain.truth_tessellation = integer(node, "truth_tessellation", truth_range.c_str(),
                                       terrain.tessellation, kMaxTessellation, fallback);
  return terrain;
}

// "scale": one number or three, each in (0, 1e6].
glm::vec3 scaleOf(const Node& node) {
  const json* value = find(node, "scale");
  if (value == nullptr) return glm::vec3(1.0f);
  const char* expectation = "a number or 3 numbers in (0, 1e6]";
  if (value->is_number()) {
    const float s = static_cast<float>(number(node, "scale", expectation, {}, positive));
    return glm::vec3(s);
  }
  const auto v = numbers(node, "scale", 3, expectation, std::nullopt, positive);
  return glm::vec3(v[0], v[1], v[2]);
}

SceneMesh parseMesh(const Node& node, int index, const std::string& base_dir) {
  SceneMesh mesh;
  mesh.id = primitiveId(node, index);
  const json* file = find(node, "file");
  if (file == nullptr || !file->is_string() || file->get<std::string>().empty())
    fail(node, "\"file\" is required (the mesh file's path, relative to the scene file)");
  mesh.file = file->get<std::string>();
  mesh.center = vec3(node, "center");
  mesh.scale = scaleOf(node);
  mesh.rotation_deg = vec3(node, "rotation_deg", glm::vec3(0.0f));
  const std::filesystem::path path = std::filesystem::path(base_dir) / mesh.file;
  mesh.path = path.string();
  scene::Mesh read;
  try {
    read = scene::readMeshFile(path.string());
  } catch (const Error& e) {
    fail(node, e.what());
  }
  // Scaled, rotated, moved; normals by the inverse transpose (the inverse scale, rotated).
  const glm::mat3 rotation = scene::eulerXYZ(mesh.rotation_deg);
  mesh.vertices.reserve(read.vertices.size());
  for (const glm::vec3& v : read.vertices) {
    const glm::vec3 world = mesh.center + rotation * (mesh.scale * v);
    if (!(std::fabs(world.x) <= kMaxMagnitude && std::fabs(world.y) <= kMaxMagnitude &&
          std::fabs(world.z) <= kMaxMagnitude))
      fail(node, "placed, a vertex of '" + mesh.file + "' lies beyond 1e6");
    mesh.vertices.push_back(world);
  }
  for (const glm::vec3& n : read.normals) {
    const glm::vec3 world = rotation * (n / mesh.scale);
    mesh.normals.push_back(glm::length(world) > 0.0f ? glm::normalize(world) : glm::vec3(0.0f));
  }
  mesh.triangles = std::move(read.triangles);
  return mesh;
}

void parsePrimitives(const Node& root, Scene& scene, const std::string& base_dir) {
  const json* list = find(root, "primitives");
  if (list == nullptr) fail(root, "\"primitives\" is required (an array of objects)");
  if (!list->is_array()) fail(root, "\"primitives\" must be an array of objects");
  for (size_t i = 0; i < list->size(); ++i) {
    const json& object = (*list)[i];
    const std::string where = "primitives[" + std::to_string(i) + "]";
    if (!object.is_object()) fail(root, where + " must be an object");
    const auto type = object.find("type");
    if (type == object.end()) fail(root, where + ": \"type\" is required");
    const std::string name = type->is_string() ? type->get<std::string>() : "";
    const Node node{object, where + " (" + name + ")"};
    const int index = static_cast<int>(i);
    if (name == "plane") {
      scene.planes.push_back(parsePlane(node, index));
    } else if (name == "box") {
      scene.boxes.push_back(parseBox(node, index));
    } else if (name == "sphere") {
      scene.spheres.push_back(parseSphere(node, index));
    } else if (name == "terrain") {
      scene.terrains.push_back(parseTerrain(node, index));
    } else if (name == "mesh") {
      scene.meshes.push_back(parseMesh(node, index, base_dir));
    } else {
      fail(root,
           where + ": \"type\" must be \"plane\", \"box\", \"sphere\", \"terrain\" or \"mesh\"");
    }
  }
}

}  // namespace

float terrainHeight(const SceneTerrain& terrain, float x, float z) {
  const double u = x - terrain.origin.x, v = z - terrain.origin.z;
  double h = terrain.origin.y;
  for (const TerrainWave& w : terrain.waves) {
    const double angle = glm::radians(static_cast<double>(w.direction_deg));
    const double along = std::cos(angle) * u + std::sin(angle) * v;
    h += w.amplitude * std::sin(2.0 * M_PI * along / w.wavelength +
                                glm::radians(static_cast<double>(w.phase_deg)));
  }
  return static_cast<float>(h);
}

Scene parseScene(const std::string& text, const std::string& base_dir) {
  const json root = parseJson(text);
  const Node node{root, ""};
  if (!root.is_object()) fail(node, "a scene must be a JSON object");
  Scene scene;
  parseCamera(node, scene);
  scene.ao_distance =
      static_cast<float>(number(node, "ao_distance", "a number in (0, 1e6]", {}, positive));
  parsePrimitives(node, scene, base_dir);
  return scene;
}

Scene loadScene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read scene '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return parseScene(text.str(), std::filesystem::path(path).parent_path().string());
  } catch (const Error& e) {
    throw Error("scene '" + path + "': " + e.what());
  }
}

}  // namespace ssao
