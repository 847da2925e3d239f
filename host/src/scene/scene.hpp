#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "ssao/camera.hpp"
#include "ssao/gbuffer.hpp"

// Minimal analytic scenes and their ray-traced ground truth: the G-buffer an SSAO pass gets
// (planar depth, world-space normals, object ids, terrain-only depth) and the cosine-weighted
// ambient visibility within the AO distance that it should estimate. The JSON format is
// described in data/scenes/README.md. World space is Y-up.
namespace ssao {

// A plane through `point` facing `normal`: infinite when `size` is zero (exact, not
// tessellated), else the rectangle centred on `point` with sides size.x along `tangent` and
// size.y along cross(tangent, normal).
struct ScenePlane {
  int id = 0;
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 size{0.0f};
  glm::vec3 tangent{1.0f, 0.0f, 0.0f};  // unit, in the plane
  bool infinite() const { return size.x == 0.0f; }
};

// A box of full extents `size` rotated about its centre by Euler angles in degrees, applied
// about X, then Y, then Z (Blender's default 'XYZ' order).
struct SceneBox {
  int id = 0;
  glm::vec3 center{0.0f};
  glm::vec3 size{1.0f};
  glm::vec3 rotation_deg{0.0f};
};

struct SceneSphere {
  int id = 0;
  glm::vec3 center{0.0f};
  float radius = 1.0f;
};

// One term of a terrain's height: amplitude * sin(2 pi (d . (x, z)) / wavelength + phase),
// d = (cos direction, sin direction) in the XZ plane, (x, z) relative to the terrain's origin.
struct TerrainWave {
  float amplitude = 0.0f;
  float wavelength = 1.0f;
  float direction_deg = 0.0f;
  float phase_deg = 0.0f;
};

// A heightfield over the size.x by size.y rectangle of the XZ plane centred on `origin`, at
// height origin.y plus the sum of `waves`. The G-buffer sees it as a grid of `tessellation`
// quads per side (two triangles each); the ground-truth AO is that of the smooth surface the
// coarse grid stands for, itself a grid of `truth_tessellation` quads per side.
struct SceneTerrain {
  int id = 0;
  glm::vec3 origin{0.0f};
  glm::vec2 size{1.0f};
  std::vector<TerrainWave> waves;
  int tessellation = 16;
  int truth_tessellation = 512;
};

// World-space height of the terrain's smooth surface at (x, z).
float terrainHeight(const SceneTerrain& terrain, float x, float z);

// A triangle mesh from a file (OBJ, PLY, STL, glTF: what Open Asset Import Library reads), scaled
// about its own origin, rotated as a box is, and moved to `center`. Loaded with the scene: its
// vertices and per-vertex normals (when the file has them for every part; else the G-buffer
// shows the facets' normals) are in world space.
struct SceneMesh {
  int id = 0;
  std::string file;  // as the scene names it (relative to the scene file)
  std::string path;  // the file read
  glm::vec3 center{0.0f};
  glm::vec3 scale{1.0f};
  glm::vec3 rotation_deg{0.0f};
  std::vector<glm::vec3> vertices;
  std::vector<glm::uvec3> triangles;
  std::vector<glm::vec3> normals;  // one per vertex, unit, or empty
};

struct Scene {
  Camera camera;
  int width = 640;
  int height = 360;
  float ao_distance = 1.0f;  // R: a ray that meets geometry within R is blocked
  std::vector<ScenePlane> planes;
  std::vector<SceneBox> boxes;
  std::vector<SceneSphere> spheres;
  std::vector<SceneTerrain> terrains;
  std::vector<SceneMesh> meshes;
};

// Parses scene JSON. Unknown keys are ignored; a missing required key or a bad value throws
// ssao::Error naming it, e.g. `primitives[2] (box): "size" must be 3 numbers > 0`.
// Mesh files are read relative to `base_dir`.
Scene parseScene(const std::string& text, const std::string& base_dir = ".");
// Reads and parses a scene file; error messages start with the path.
Scene loadScene(const std::string& path);

struct SceneRenderOptions {
  int width = 0;   // 0: the scene's; with only one of width/height given, the other keeps
  int height = 0;  // the scene's aspect ratio
  int spp = 256;   // AO rays per pixel
  unsigned seed = 1;
  int threads = 0;        // 0: every hardware thread
  bool progress = false;  // a progress bar on stderr
};

// Depth written where a ray meets nothing: Cycles' value.
constexpr float kSceneSkyDepth = 1e10f;

// Row-major buffers, row 0 = top, one value per pixel, sampled at the exact pixel centre.
struct SceneRender {
  int width = 0, height = 0;
  std::vector<float> depth;          // planar depth; kSceneSkyDepth where nothing is hit
  std::vector<float> nx, ny, nz;     // world-space geometric normal facing the camera; sky 0
  std::vector<float> object_id;      // the primitive's id; -1 for sky
  std::vector<float> terrain_depth;  // planar depth of the coarse terrain alone, else sky
  std::vector<float> ao;             // cosine-weighted visibility within R, 1 = open; sky 1
  std::vector<float> ao_stderr;      // binomial standard error of `ao`: sqrt(ao (1 - ao) / spp)
  Camera camera;
  float ao_distance = 1.0f;
  int spp = 0;
  unsigned seed = 0;
  double seconds = 0.0;          // the whole render, acceleration structures included
  double rays_per_second = 0.0;  // every ray cast (primary and AO) over the tracing time
};

// Ray traces the scene (Embree). Deterministic for a seed, whatever the thread count.
SceneRender renderScene(const Scene& scene, const SceneRenderOptions& options);

// The camera JSON of the CLI contract (cameraToJson's fields) plus "ao_distance", "spp" and
// "seed": what `ssao render` reads beside the EXR or from its Note attribute.
std::string sceneCameraJson(const SceneRender& render);

// The render's G-buffer for the effect: its depth, its normals (interleaved) and its terrain
// depth; the camera is render.camera.
GBuffer sceneGBuffer(const SceneRender& render);

// Writes the render as FLOAT channels Z, N.X, N.Y, N.Z, id, terrain.Z, AO.Y, AO.stderr, with
// sceneCameraJson in the Note attribute, via a temporary file renamed into place.
void writeSceneExr(const std::string& path, const SceneRender& render);

}  // namespace ssao
