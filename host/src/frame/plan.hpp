#pragma once
// A frame as data: the images it works on and the ordered list of passes that fill them, made
// by one planner from the frame, the settings and the config variables. Both backends
// (opencl/backend.cpp, reference/backend.cpp) run the same list; neither knows the chain.
#include <string>
#include <vector>

#include "frame/params.hpp"
#include "frame/passes.hpp"
#include "ssao/effect.hpp"

namespace ssao {

// What RenderSSAOEffect runs, and where BlurSSAO picks up.
struct FramePlan {
  bool off = false;  // r_ssao_quality = 0: AO = 1, nothing runs
  ScreenParams full{}, half{};
  bool upload_normals = false, upload_terrain = false;  // besides the depth
  Image depth_input = Image::Depth;  // where the frame's depth goes (DepthIn when encoded)
  std::vector<Pass> render;
  std::vector<Pass> finish;  // after BlurSSAO's passes and the upsample (double depth's AO blur)
  // The work resolution's AO, scratch and depth, and the full-resolution depth after the
  // double-depth combine: what the blur and the upsample read.
  Image ao = Image::Ao, scratch = Image::AoScratch, depth = Image::Depth;
  Image full_depth = Image::Depth;
  Image normals = Image::Normals;  // the work resolution's view-space normals (the blur reads them)
  Image tiles = Image::SurfaceTiles;  // and which of its tiles hold a surface
  Image ray_depth = Image::RayDepth;  // its depth with a border (cl/ray_depth.cl)
  Image output = Image::Ao;           // where the frame's AO ends up
  bool half_scale = false;
  float blur_open_tolerance = 0.0f;  // the blur keeps tiles of AO within this of 1 (plan.cpp)
};

// Which of a frame's inputs it has (host arrays or device buffers).
struct FrameInputs {
  bool depth = false, normals = false, terrain = false;
};

// Checks the frame, settings and variables before any work is done (throws ssao::Error). The
// first form takes the inputs from the frame's arrays.
FramePlan planFrame(const FrameInput& frame, const SSAOSettings& settings, const ConfigVars& vars,
                    int width, int height);
FramePlan planFrame(const FrameInput& frame, const FrameInputs& inputs,
                    const SSAOSettings& settings, const ConfigVars& vars, int width, int height);
// BlurSSAO: `pass_count` h+v passes of the depth-aware blur, then (half scale) the upsample,
// then the plan's finish. The result is in plan.output.
std::vector<Pass> planBlur(const FramePlan& plan, const SSAOSettings& settings, int pass_count);

// The sizes of the frame's images (the backends allocate them).
ImageSizes imageSizes(const FramePlan& plan);

ScreenParams screenParams(const Camera& camera, int width, int height, float sky_depth);
// The half-resolution screen of r_half_scale_ssao: ceil(w/2) x ceil(h/2), same camera. Each
// half-resolution pixel stands for its 2x2 block (see cl/resample.cl).
ScreenParams halfScreen(const ScreenParams& full);

// The parameters of each kernel, and the tables of those that have any, from the settings
// (shared with the kernel tests). They take the ray march or horizon search as planFrame
// validated it.
NormalsParams normalsParams(const ScreenParams& screen, bool has_input, const glm::mat3& to_view);
SurfaceTilesParams surfaceTilesParams(const ScreenParams& screen);
BlockPlanesParams blockPlanesParams(const ScreenParams& screen);
RaycastParams raycastParams(const ScreenParams& screen, const SSAOSettings& settings,
                            const RayMarch& march, unsigned int seed);
RaycastTables raycastTables(const SSAOSettings& settings, const RayMarch& march);
DetailParams detailParams(const ScreenParams& screen, const SSAOSettings& settings,
                          const RayMarch& march, unsigned int seed);
DetailTables detailTables(const RayMarch& march);
GtaoParams gtaoParams(const ScreenParams& screen, const SSAOSettings& settings,
                      const HorizonSearch& search, bool tiled, unsigned int seed);
GtaoTables gtaoTables(const SSAOSettings& settings, const HorizonSearch& search);
BlurParams blurParams(const ScreenParams& screen, const SSAOSettings& settings, bool horizontal);
BlurTilesParams blurTilesParams(const BlurParams& blur);
LinearizeDepthParams linearizeDepthParams(const ScreenParams& screen, const Camera& camera,
                                          DepthEncoding encoding);
ResampleParams resampleParams(const ScreenParams& full, bool has_normals);
// Double depth at the full screen: the passes work at halfScreen(full).
TerrainBlurParams terrainBlurParams(const ScreenParams& full, float radius, bool horizontal);
CombineTerrainParams combineTerrainParams(const ScreenParams& full, bool has_normals);
TerrainAoParams terrainAoParams(const ScreenParams& full, float radius, bool horizontal);

// The rotation that takes the frame's normals into view space.
glm::mat3 normalsToView(const FrameInput& frame);

}  // namespace ssao
