#include "effect_runner.hpp"

#include "cl_test_env.hpp"

namespace ssao::testing {

std::vector<float> runEffect(const RenderedGBuffer& g, const Camera& camera,
                             const SSAOSettings& settings, const ConfigVars& vars) {
  FrameInput frame;
  frame.width = g.width;
  frame.height = g.height;
  frame.depth = g.depth.data();
  frame.normals = g.normals.empty() ? nullptr : g.normals.data();
  frame.normal_space = NormalSpace::World;
  frame.camera = camera;
  auto effect = makeOpenCLEffect(testDevice(), g.width, g.height);
  effect->RenderSSAOEffect(frame, settings, vars);
  effect->BlurSSAO(settings);
  return effect->ao();
}

}  // namespace ssao::testing
