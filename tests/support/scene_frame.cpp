#include "scene_frame.hpp"

#include <map>
#include <memory>
#include <tuple>

namespace ssao::testing {

FrameInput SceneFrame::input(bool with_terrain) const {
  FrameOptions options;
  options.terrain = with_terrain;
  return gbuffer.view(render.camera, options);
}

const SceneFrame& sceneFrame(const std::string& name, int width, int height, int spp,
                             bool smooth_terrain) {
  static std::map<std::tuple<std::string, int, int, int, bool>, std::unique_ptr<SceneFrame>> cache;
  auto& slot = cache[{name, width, height, spp, smooth_terrain}];
  if (!slot) {
    Scene scene = loadScene(std::string(SSAO_DATA_DIR) + "/scenes/" + name + ".json");
    if (smooth_terrain)
      for (SceneTerrain& terrain : scene.terrains)
        terrain.tessellation = terrain.truth_tessellation;
    SceneRenderOptions options;
    options.width = width;
    options.height = height;
    options.spp = spp;
    slot = std::make_unique<SceneFrame>();
    slot->render = renderScene(scene, options);
    slot->gbuffer = sceneGBuffer(slot->render);
  }
  return *slot;
}

}  // namespace ssao::testing
