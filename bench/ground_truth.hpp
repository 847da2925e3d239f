#pragma once
// The scenes of data/scenes ray traced by the scene renderer at one size, with their ground-truth
// AO, cached as EXR files (writeSceneExr) so that a later run reads them instead.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "ssao/camera.hpp"
#include "ssao/effect.hpp"
#include "ssao/gbuffer.hpp"

namespace ssao::bench {

struct TruthFrame {
  std::string name;  // the scene file's stem
  GBuffer gbuffer;   // world-space normals
  std::vector<float> truth;
  Camera camera;
  float ao_distance = 1.0f;
  FrameInput input() const;
};

// The scene files of `scenes_dir`, sorted.
std::vector<std::filesystem::path> sceneFiles(const std::filesystem::path& scenes_dir);

// Renders `scene` (or reads the cache entry in `cache_dir` when it is newer than the scene file).
TruthFrame truthFrame(const std::filesystem::path& scene, const std::filesystem::path& cache_dir,
                      int width, int height, int spp);

}  // namespace ssao::bench
