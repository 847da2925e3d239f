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

std::vector<float> runEffect(const GBuffer& g, const Camera& camera, const SSAOSettings& settings,
                             const ConfigVars& vars) {
  return runEffect(g.view(camera), settings, vars);
}

}  // namespace ssao::testing
