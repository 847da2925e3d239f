#include "effect_runner.hpp"

#include "cl_test_env.hpp"

namespace ssao::testing {

std::vector<float> runEffect(const FrameInput& frame, const SSAOSettings& settings,
                             const ConfigVars& vars, bool reference) {
  auto effect = reference ? makeReferenceEffect(frame.width, frame.height)
                          : makeOpenCLEffect(testDevice(), frame.width, frame.height);
  effect->RenderSSAOEffect(frame, settings, vars);
  effect->BlurSSAO(settings);
  return effect->ao();
}

std::vector<float> runEffect(const RenderedGBuffer& g, const Camera& camera,
                             const SSAOSettings& settings, const ConfigVars& vars) {
  FrameInput frame;
  frame.width = g.width;
  frame.height = g.height;
  frame.depth = g.depth.data();
  frame.normals = g.normals.empty() ? nullptr : g.normals.data();
  frame.normal_space = NormalSpace::World;
  frame.camera = camera;
  return runEffect(frame, settings, vars);
}

}  // namespace ssao::testing
