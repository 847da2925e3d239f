// A scene render as a G-buffer EXR that `ssao render` reads directly.
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "io/json_number.hpp"
#include "scene/scene.hpp"
#include "ssao/exr_io.hpp"

namespace ssao {

std::string sceneCameraJson(const SceneRender& render) {
  // Ordered, so the file reads like cameraToJson's with the scene's fields after it.
  nlohmann::ordered_json object = nlohmann::ordered_json::parse(cameraToJson(render.camera));
  object["ao_distance"] = shortestDouble(render.ao_distance);
  object["spp"] = render.spp;
  object["seed"] = render.seed;
  return object.dump(2) + "\n";
}

GBuffer sceneGBuffer(const SceneRender& render) {
  GBuffer g;
  g.width = render.width;
  g.height = render.height;
  g.depth = render.depth;
  g.normals.reserve(render.depth.size());
  for (size_t i = 0; i < render.depth.size(); ++i)
    g.normals.emplace_back(render.nx[i], render.ny[i], render.nz[i]);
  g.terrain_depth = render.terrain_depth;
  return g;
}

void writeSceneExr(const std::string& path, const SceneRender& render) {
  ExrChannels image;
  image.width = render.width;
  image.height = render.height;
  image.names = {"Z", "N.X", "N.Y", "N.Z", "id", "terrain.Z", "AO.Y", "AO.stderr"};
  image.values = {render.depth,         render.nx, render.ny,       render.nz, render.object_id,
                  render.terrain_depth, render.ao, render.ao_stderr};
  writeExr(path, image, sceneCameraJson(render));
}

}  // namespace ssao
