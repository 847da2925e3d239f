#pragma once
// A frame as data: the images it works on and the ordered list of passes that fill them, made
// by one planner from the frame, the settings and the config variables. Both backends
// (opencl/backend.cpp, reference/backend.cpp) run the same list; neither knows the chain.
#include <string>
#include <variant>
#include <vector>

#include "frame/params.hpp"
#include "ssao/effect.hpp"

namespace ssao {

// The images of a frame. Each has a fixed resolution (full, or the half of r_half_scale_ssao)
// and channel count (normals: 3, as planes on OpenCL devices).
enum class Image {
  None,  // an optional input that is absent
  Depth,
  NormalsIn,
  Terrain,  // r_double_depth_ssao: the terrain alone, then at half resolution, blurred
  HalfTerrain,
  TerrainSmooth,
  TerrainScratch,
  Combined,         // the scene laid over the smoothed terrain
  TerrainGeometry,  // then, after the effect, at half resolution: terrain (+depth) or not (-depth)
  TerrainAo,
  TerrainAoScratch,
  TerrainAoChange,
  Normals,
  Ao,  // the effect's output
  AoScratch,
  HalfDepth,
  HalfNormalsIn,
  HalfNormals,
  HalfAo,
  HalfAoScratch,
  Count
};

struct ImageShape {
  bool half;     // at the half-resolution screen
  int channels;  // 1, or 3 for normals
};
ImageShape imageShape(Image image);

// The operations, one per kernel, each with its parameter struct (cl/params.h) and its images.
struct NormalsOp {
  NormalsParams params;
  Image depth, normals_in, out;  // normals_in may be None
};
struct RaycastOp {
  RaycastParams params;
  Image depth, normals, ao;
};
struct GtaoOp {
  GtaoParams params;
  Image depth, normals, ao;
};
struct DetailOp {  // multiplies ao in place
  DetailParams params;
  Image depth, normals, ao;
};
struct BlurOp {
  BlurParams params;
  Image ao_in, depth, ao_out;
};
struct DownsampleOp {
  ResampleParams params;
  Image depth, normals_in, half_depth, half_normals;  // normals_in may be None
};
struct UpsampleOp {
  ResampleParams params;
  Image half_ao, half_depth, depth, ao;
};
struct TerrainDownsampleOp {
  ResampleParams params;
  Image terrain, half_terrain;
};
struct TerrainBlurOp {
  TerrainBlurParams params;
  Image in, out;
};
struct CombineTerrainOp {  // also marks the input normals of terrain pixels the blur moved unusable
  CombineTerrainParams params;
  Image depth, terrain, terrain_smooth, combined, normals;  // normals may be None
};
struct TerrainAoDownOp {
  TerrainAoParams params;
  Image depth, terrain, ao, half_geometry, half_ao;
};
struct TerrainAoBlurOp {  // vertical: writes the change from ao_base
  TerrainAoParams params;
  Image geometry, ao_in, ao_base, out;
};
struct TerrainAoUpOp {  // ao_out = ao_in + the blur's change
  TerrainAoParams params;
  Image depth, terrain, half_change, ao_in, ao_out;
};
using Operation = std::variant<NormalsOp, RaycastOp, GtaoOp, DetailOp, BlurOp, DownsampleOp,
                               UpsampleOp, TerrainDownsampleOp, TerrainBlurOp, CombineTerrainOp,
                               TerrainAoDownOp, TerrainAoBlurOp, TerrainAoUpOp>;

struct Pass {
  const char* name;  // its name in timings and reports
  Operation op;
};

// What RenderSSAOEffect runs, and where BlurSSAO picks up.
struct FramePlan {
  bool off = false;  // r_ssao_quality = 0: AO = 1, nothing runs
  ScreenParams full{}, half{};
  bool upload_normals = false, upload_terrain = false;  // besides the depth
  std::vector<Pass> render;
  std::vector<Pass> finish;  // after BlurSSAO's passes and the upsample (double depth's AO blur)
  // The work resolution's AO, scratch and depth, and the full-resolution depth after the
  // double-depth combine: what the blur and the upsample read.
  Image ao = Image::Ao, scratch = Image::AoScratch, depth = Image::Depth;
  Image full_depth = Image::Depth;
  Image output = Image::Ao;  // where the frame's AO ends up
  bool half_scale = false;
};

// Checks the frame, settings and variables before any work is done (throws ssao::Error).
FramePlan planFrame(const FrameInput& frame, const SSAOSettings& settings, const ConfigVars& vars,
                    int width, int height);
// BlurSSAO: `pass_count` h+v passes of the depth-aware blur, then (half scale) the upsample,
// then the plan's finish. The result is in plan.output.
std::vector<Pass> planBlur(const FramePlan& plan, const SSAOSettings& settings, int pass_count);

ScreenParams screenParams(const Camera& camera, int width, int height, float sky_depth);
// The half-resolution screen of r_half_scale_ssao: ceil(w/2) x ceil(h/2), same camera. Each
// half-resolution pixel stands for its 2x2 block (see cl/resample.cl).
ScreenParams halfScreen(const ScreenParams& full);

// The parameters of each kernel from the settings (shared with the kernel tests).
NormalsParams normalsParams(const ScreenParams& screen, bool has_input, const glm::mat3& to_view);
RaycastParams raycastParams(const ScreenParams& screen, const SSAOSettings& settings,
                            const RayMarch& march, unsigned int seed);
DetailParams detailParams(const ScreenParams& screen, const SSAOSettings& settings,
                          const RayMarch& march, unsigned int seed);
GtaoParams gtaoParams(const ScreenParams& screen, const SSAOSettings& settings,
                      const HorizonSearch& search, bool tiled, unsigned int seed);
BlurParams blurParams(const ScreenParams& screen, const SSAOSettings& settings, bool horizontal);
ResampleParams resampleParams(const ScreenParams& full, bool has_normals);
// Double depth at the full screen: the passes work at halfScreen(full).
TerrainBlurParams terrainBlurParams(const ScreenParams& full, float radius, bool horizontal);
CombineTerrainParams combineTerrainParams(const ScreenParams& full, bool has_normals);
TerrainAoParams terrainAoParams(const ScreenParams& full, float radius, bool horizontal);

// The rotation that takes the frame's normals into view space.
glm::mat3 normalsToView(const FrameInput& frame);

}  // namespace ssao
