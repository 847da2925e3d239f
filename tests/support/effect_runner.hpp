#pragma once
#include <vector>

#include "analytic_scene.hpp"
#include "ssao/effect.hpp"

namespace ssao::testing {

// Runs the OpenCL effect (on testDevice()) on an analytic G-buffer, with its world normals
// (reconstructed from depth when g.normals is empty).
std::vector<float> runEffect(const RenderedGBuffer& g, const Camera& camera,
                             const SSAOSettings& settings, const ConfigVars& vars = {});

}  // namespace ssao::testing
