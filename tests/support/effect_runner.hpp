#pragma once
#include <vector>

#include "analytic_scene.hpp"
#include "ssao/effect.hpp"
#include "ssao/gbuffer.hpp"

namespace ssao::testing {

// Runs an effect through RenderSSAOEffect and BlurSSAO: OpenCL on testDevice(), or the C++
// reference.
std::vector<float> runEffect(const FrameInput& frame, const SSAOSettings& settings,
                             const ConfigVars& vars = {}, bool reference = false);

// The same on a G-buffer with its world normals (reconstructed from depth when g.normals is
// empty) and its terrain depth if any, on OpenCL.
std::vector<float> runEffect(const GBuffer& g, const Camera& camera, const SSAOSettings& settings,
                             const ConfigVars& vars = {});

}  // namespace ssao::testing
