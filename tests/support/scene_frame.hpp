#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "effect_runner.hpp"
#include "scene/scene.hpp"
#include "ssao/effect.hpp"
#include "ssao/gbuffer.hpp"

namespace ssao::testing {

// A committed scene (data/scenes/NAME.json) ray traced at a test size, with its ground truth,
// ready to feed the effect. Rendered once per process and size. With smooth_terrain, its
// terrains are meshed as finely as their ground truth: the smooth surface a coarse mesh stands
// for, without facets.
struct SceneFrame {
  SceneRender render;
  GBuffer gbuffer;  // sceneGBuffer(render): world-space normals
  FrameInput input(bool with_terrain = false) const;
};

const SceneFrame& sceneFrame(const std::string& name, int width, int height, int spp,
                             bool smooth_terrain = false);

}  // namespace ssao::testing
