#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "ssao/pass_args.hpp"

// A plain, scalar C++ version of every kernel in cl/: the oracle of the kernel tests and the
// `--device reference` path. Written to be read; each function mirrors one kernel.
namespace ssao::reference {

// cl/normals.cl. normals_in may be null (reconstruct everywhere). out: unit view-space normals
// facing the camera.
void normals(const ScreenArgs& screen, const NormalArgs& args, const float* depth,
             const glm::vec3* normals_in, glm::vec3* out);

// cl/raycast.cl.
void raycast(const ScreenArgs& screen, const RaycastArgs& args, const float* depth,
             const glm::vec3* normals, float* ao);

// cl/raycast.cl built with DETAIL_PATH: multiplies ao in place by the detail shadowing.
void detail(const ScreenArgs& screen, const DetailArgs& args, const float* depth,
            const glm::vec3* normals, float* ao);

// cl/resample.cl. normals may be null (half_normals is then left as it is).
void downsample(const ScreenArgs& full, const float* depth, const glm::vec3* normals,
                float* half_depth, glm::vec3* half_normals);
void upsample(const ScreenArgs& full, const float* half_ao, const float* half_depth,
              const float* depth, float* ao);

// cl/terrain.cl: one 1-D pass of the terrain blur.
void terrainBlurPass(const ScreenArgs& screen, float radius, int step_x, int step_y,
                     const float* in, float* out);

// cl/terrain.cl. normals may be null.
void combineTerrain(const ScreenArgs& screen, const float* depth, const float* terrain,
                    const float* terrain_smooth, float* combined, glm::vec3* normals);

// cl/blur.cl: one 1-D pass along (step_x, step_y).
void blurPass(const ScreenArgs& screen, const BlurArgs& args, int step_x, int step_y,
              const float* ao_in, const float* depth, float* ao_out);

}  // namespace ssao::reference
