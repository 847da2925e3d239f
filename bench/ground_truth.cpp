#include "ground_truth.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "scene/scene.hpp"
#include "ssao/exr_io.hpp"

namespace ssao::bench {

namespace fs = std::filesystem;

FrameInput TruthFrame::input() const {
  return gbuffer.view(camera);
}

std::vector<fs::path> sceneFiles(const fs::path& scenes_dir) {
  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(scenes_dir))
    if (e.path().extension() == ".json") scenes.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

TruthFrame truthFrame(const fs::path& scene, const fs::path& cache_dir, int width, int height,
                      int spp) {
  const fs::path cached =
      cache_dir / (scene.stem().string() + "_" + std::to_string(width) + "x" +
                   std::to_string(height) + "_spp" + std::to_string(spp) + ".exr");
  if (!fs::exists(cached) || fs::last_write_time(cached) < fs::last_write_time(scene)) {
    SceneRenderOptions options;
    options.width = width;
    options.height = height;
    options.spp = spp;
    fs::create_directories(cache_dir);
    writeSceneExr(cached.string(), renderScene(loadScene(scene.string()), options));
  }
  ChannelRequest channels;
  channels.depth = "Z";
  channels.normal_prefix = "N";
  TruthFrame f;
  f.name = scene.stem().string();
  f.gbuffer = readGBuffer(cached.string(), channels);
  f.truth = readExrChannels(cached.string(), {"AO.Y"}).values[0];
  f.camera = cameraFromJson(f.gbuffer.note);
  f.ao_distance = nlohmann::json::parse(f.gbuffer.note).at("ao_distance").get<float>();
  return f;
}

}  // namespace ssao::bench
