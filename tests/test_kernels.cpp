// Each OpenCL kernel against its C++ reference (host/src/reference/), on structured
// random inputs at sizes that are and are not multiples of the work-group size, with guard bands
// around every output to catch out-of-bounds writes. Each pass is the op a frame's plan would
// hold (its images named as there) run on the test's buffers, in its descriptor's image order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <random>
#include <tuple>

#include "cl_test_env.hpp"
#include "frame/plan.hpp"
#include "opencl/kernels.hpp"
#include "reference/kernels.hpp"
#include "test_inputs.hpp"

namespace ssao::testing {
namespace {

struct Size {
  int width, height;
};

class KernelVsReference : public ::testing::TestWithParam<Size> {
 protected:
  int w() const { return GetParam().width; }
  int h() const { return GetParam().height; }
  size_t n() const { return static_cast<size_t>(w()) * h(); }
};

// Normals: reconstruction agrees to float rounding (both compute the same differences).
constexpr float kNormalTolerance = 1e-4f;
// Blur: a weighted mean of the same floats; exp() differs by a few ulp.
constexpr float kBlurTolerance = 1e-4f;

// The surface tiles of the depth in `d_depth`, by the kernel (KernelVsReference.SurfaceTiles
// compares it with the reference).
// The device's tiles are ints (cl/tiles.h), the reference's floats.
GuardedBuffer<int> deviceTiles(Device& dev, Kernels& kernels, const ScreenParams& s,
                               GuardedBuffer<float>& d_depth) {
  const SurfaceTilesParams p = surfaceTilesParams(s);
  GuardedBuffer<int> d_tiles(dev, static_cast<size_t>(p.tiles_x) * p.tiles_y);
  kernels.run(SurfaceTilesOp{p, Image::Depth, Image::SurfaceTiles},
              {&d_depth.buffer(), &d_tiles.buffer()});
  return d_tiles;
}

// The normals the reference reconstructs from the depth (no input normals).
std::vector<glm::vec3> referenceNormals(const ScreenParams& s, const std::vector<float>& depth) {
  std::vector<glm::vec3> normals(depth.size());
  reference::normals(normalsParams(s, false, glm::mat3(1.0f)), depth.data(), nullptr,
                     surfaceTilesOf(s, depth).data(), normals.data());
  return normals;
}

// The object widths of the depth in `d_depth`, by the kernel (KernelVsReference.OccluderWidths
// compares it with the reference).
GuardedBuffer<float> deviceWidths(Device& dev, Kernels& kernels, const ScreenParams& s,
                                  GuardedBuffer<float>& d_depth) {
  GuardedBuffer<float> d_widths(dev, static_cast<size_t>(s.width) * s.height);
  kernels.run(OccluderWidthOp{{s}, Image::Depth, Image::OccluderWidths},
              {&d_depth.buffer(), &d_widths.buffer()});
  return d_widths;
}

std::vector<float> referenceWidths(const ScreenParams& s, const std::vector<float>& depth) {
  std::vector<float> widths(depth.size());
  reference::occluderWidths({s}, depth.data(), widths.data());
  return widths;
}

// The sampling's depth of the depth in `d_depth`, by the kernel (KernelVsReference.RayDepth
// compares it with the reference, rayDepthOf).
GuardedBuffer<float> deviceRayDepth(Device& dev, Kernels& kernels, const ScreenParams& s,
                                    GuardedBuffer<float>& d_depth) {
  GuardedBuffer<float> d_ray_depth(dev, SSAO_RAY_DEPTH_COUNT(s.width, s.height));
  kernels.run(RayDepthOp{{s}, Image::Depth, Image::RayDepth},
              {&d_depth.buffer(), &d_ray_depth.buffer()});
  return d_ray_depth;
}

void runNormalsCase(const ScreenParams& s, bool with_input, const glm::mat3& to_view) {
  Device& dev = testDevice();
  Kernels kernels(dev);
  const size_t n = static_cast<size_t>(s.width) * s.height;
  const auto depth = s.height % 2 ? skyWithIslands(s.width, s.height, 7)
                                  : structuredRandomDepth(s.width, s.height, 7);
  const auto normals_in = randomNormals(s.width, s.height, 11);
  const auto normals_in_planar = planarNormals(normals_in.data(), n);
  const NormalsParams args = normalsParams(s, with_input, to_view);

  GuardedBuffer<float> d_depth(dev, n, depth.data());
  GuardedBuffer<float> d_in(dev, 3 * n, normals_in_planar.data());
  GuardedBuffer<float> d_out(dev, 3 * n);
  const Image input = with_input ? Image::NormalsIn : Image::None;
  GuardedBuffer<int> d_tiles = deviceTiles(dev, kernels, s, d_depth);
  kernels.run(NormalsOp{args, Image::Depth, input, Image::SurfaceTiles, Image::Normals},
              {&d_depth.buffer(), with_input ? &d_in.buffer() : nullptr, &d_tiles.buffer(),
               &d_out.buffer()});
  const auto got = interleavedNormals(d_out.read());
  std::vector<glm::vec3> want(n);
  reference::normals(args, depth.data(), with_input ? normals_in.data() : nullptr,
                     surfaceTilesOf(s, depth).data(), want.data());

  EXPECT_TRUE(d_out.intact()) << "write outside the output";
  size_t bad = 0;
  for (size_t i = 0; i < n; ++i) {
    const float err = glm::length(got[i] - want[i]);
    if (!(err <= kNormalTolerance)) ++bad;
    ASSERT_TRUE(std::isfinite(got[i].x) && std::isfinite(got[i].y) && std::isfinite(got[i].z));
  }
  EXPECT_EQ(bad, 0u) << "of " << n << " pixels";
}

// A parameter flag that disagrees with the pass's optional image, or an image without its
// buffer, is an error before anything is enqueued: the kernel would read past the stand-in.
TEST(KernelLaunch, AnOptionalImageMustAgreeWithItsFlagAndBuffer) {
  Device& dev = testDevice();
  Kernels kernels(dev);
  const ScreenParams s = testScreen(16, 8);
  GuardedBuffer<float> d_depth(dev, 16 * 8), d_in(dev, 3 * 16 * 8), d_out(dev, 3 * 16 * 8);
  GuardedBuffer<float> d_tiles(dev, 1);
  const NormalsParams with_input = normalsParams(s, true, glm::mat3(1.0f));
  const Image tiles = Image::SurfaceTiles;
  EXPECT_THROW(kernels.run(NormalsOp{with_input, Image::Depth, Image::None, tiles, Image::Normals},
                           {&d_depth.buffer(), nullptr, &d_tiles.buffer(), &d_out.buffer()}),
               Error);
  EXPECT_THROW(
      kernels.run(NormalsOp{with_input, Image::Depth, Image::NormalsIn, tiles, Image::Normals},
                  {&d_depth.buffer(), nullptr, &d_tiles.buffer(), &d_out.buffer()}),
      Error);
  EXPECT_NO_THROW(
      kernels.run(NormalsOp{with_input, Image::Depth, Image::NormalsIn, tiles, Image::Normals},
                  {&d_depth.buffer(), &d_in.buffer(), &d_tiles.buffer(), &d_out.buffer()}));
}

// Hardware depth: both compute the same expressions; OpenCL C's division may be 2.5 ulp off.
TEST_P(KernelVsReference, LinearizeDepth) {
  Device& dev = testDevice();
  Kernels kernels(dev);
  std::vector<float> raw = structuredRandomDepth(w(), h(), 19);
  for (size_t i = 0; i < raw.size(); ++i) raw[i] = std::fmod(raw[i], 1.1f);  // some beyond far
  if (!raw.empty()) raw[0] = std::nanf("");
  GuardedBuffer<float> d_raw(dev, n(), raw.data()), d_out(dev, n());
  for (const bool ortho : {false, true})
    for (const DepthEncoding encoding : {DepthEncoding::ZeroToOne, DepthEncoding::ReversedZ}) {
      ScreenParams s = testScreen(w(), h());
      s.ortho = ortho;
      Camera camera;
      camera.near_clip = 0.25f;
      camera.far_clip = 40.0f;
      const LinearizeDepthParams args = linearizeDepthParams(s, camera, encoding);
      kernels.run(LinearizeDepthOp{args, Image::DepthIn, Image::Depth},
                  {&d_raw.buffer(), &d_out.buffer()});
      std::vector<float> want(n());
      reference::linearizeDepth(args, raw.data(), want.data());
      const auto got = d_out.read();
      EXPECT_TRUE(d_out.intact());
      for (size_t i = 0; i < n(); ++i) {
        if (std::isinf(want[i])) {
          ASSERT_EQ(got[i], want[i]) << i;
        } else {
          // A few ulp of far (the device may fuse a multiply-add), magnified by z / near in a
          // perspective's denominator close to the far plane.
          const float z = std::fabs(want[i]), f = camera.far_clip;
          ASSERT_NEAR(got[i], want[i], 4e-7f * (f + z) * (1.0f + z / camera.near_clip)) << i;
        }
      }
    }
}

TEST_P(KernelVsReference, NormalsReconstructed) {
  runNormalsCase(testScreen(w(), h()), false, glm::mat3(1.0f));
}

TEST_P(KernelVsReference, NormalsFromWorldSpaceInput) {
  const glm::mat3 rot =
      glm::mat3(glm::vec3(0.6f, 0.0f, -0.8f), glm::vec3(0, 1, 0), glm::vec3(0.8f, 0.0f, 0.6f));
  runNormalsCase(testScreen(w(), h()), true, rot);
}

// The test screen seen by an orthographic camera 8 units wide.
ScreenParams orthographicScreen(int width, int height) {
  ScreenParams s = testScreen(width, height);
  s.ortho = 1;
  s.scale_x = 4.0f;
  s.scale_y = 4.0f * height / width;
  return s;
}

TEST_P(KernelVsReference, NormalsOrthographic) {
  runNormalsCase(orthographicScreen(w(), h()), false, glm::mat3(1.0f));
}

// The blocks the kernels find open for `rays` (block_planes.cl, open_blocks.cl), each pass
// checked against its reference on the way: the summaries to float rounding, the blocks
// exactly, from the same summaries.
GuardedBuffer<int> deviceOpenBlocks(Device& dev, Kernels& kernels, const RaycastParams& rays,
                                    GuardedBuffer<float>& d_ray_depth,
                                    GuardedBuffer<float>& d_normals,
                                    const std::vector<float>& ray_depth,
                                    const std::vector<glm::vec3>& normals) {
  const ScreenParams& s = rays.screen;
  const BlockPlanesParams p = blockPlanesParams(s);
  const size_t blocks = static_cast<size_t>(p.blocks_x) * p.blocks_y;
  const size_t columns = static_cast<size_t>(s.width) * p.blocks_y;
  GuardedBuffer<float> d_columns(dev, SSAO_PLANE_COLUMN_CHANNELS * columns);
  GuardedBuffer<float> d_planes(dev, SSAO_PLANE_CHANNELS * blocks);
  GuardedBuffer<int> d_open(dev, blocks);
  kernels.run(PlaneColumnsOp{p, Image::RayDepth, Image::Normals, Image::PlaneColumns},
              {&d_ray_depth.buffer(), &d_normals.buffer(), &d_columns.buffer()});
  kernels.run(
      BlockPlanesOp{p, Image::RayDepth, Image::Normals, Image::PlaneColumns, Image::BlockPlanes},
      {&d_ray_depth.buffer(), &d_normals.buffer(), &d_columns.buffer(), &d_planes.buffer()});
  const std::vector<float> planes = d_planes.read();
  std::vector<float> want_columns(SSAO_PLANE_COLUMN_CHANNELS * columns);
  std::vector<float> want(SSAO_PLANE_CHANNELS * blocks);
  reference::planeColumns(p, ray_depth.data(), normals.data(), want_columns.data());
  reference::blockPlanes(p, ray_depth.data(), normals.data(), want_columns.data(), want.data());
  EXPECT_TRUE(d_columns.intact() && d_planes.intact()) << "write outside the summaries";
  // Each channel to rounding, relative to the value and to the channel's largest finite value
  // (its terms cancel). The plane functions divide by dot(p, n), which vanishes where a pixel
  // sees its plane edge-on: a random normal makes a few such pixels, whose blocks may differ more
  // (a block's decision is only ever safe from its summary: see below and the AO check).
  for (int c = 0; c < SSAO_PLANE_CHANNELS; ++c) {
    float scale = 0.0f;
    for (size_t b = 0; b < blocks; ++b)
      if (std::isfinite(want[c * blocks + b]))
        scale = std::max(scale, std::fabs(want[c * blocks + b]));
    size_t bad = 0;
    for (size_t b = 0; b < blocks; ++b) {
      const float got = planes[c * blocks + b], ref = want[c * blocks + b];
      bad += !(got == ref || std::fabs(got - ref) <= 1e-3f * std::fabs(ref) + 1e-5f * scale);
    }
    EXPECT_LE(bad, blocks / 100 + 1) << "of " << blocks << " blocks differ in channel " << c;
  }

  const OpenBlocksParams op{rays, p.blocks_x, p.blocks_y};
  GuardedBuffer<float> d_want_planes(dev, want.size(), want.data());
  kernels.run(OpenBlocksOp{op, Image::BlockPlanes, Image::OpenBlocks},
              {&d_want_planes.buffer(), &d_open.buffer()});
  const std::vector<int> from_reference = d_open.read();
  std::vector<float> open(blocks);
  reference::openBlocks(op, want.data(), open.data());
  for (size_t b = 0; b < blocks; ++b)
    EXPECT_EQ(from_reference[b], static_cast<int>(open[b])) << "block " << b;
  kernels.run(OpenBlocksOp{op, Image::BlockPlanes, Image::OpenBlocks},
              {&d_planes.buffer(), &d_open.buffer()});
  EXPECT_TRUE(d_open.intact()) << "write outside the blocks";
  return d_open;
}

// The tiles the ray casting samples, by the kernel, checked against the reference.
GuardedBuffer<int> deviceRayTiles(Device& dev, Kernels& kernels, const RaycastParams& rays,
                                  GuardedBuffer<int>& d_tiles, GuardedBuffer<int>& d_open) {
  const OpenBlocksParams op{rays, ssao_tile_count(rays.screen.width, SSAO_PLANE_BLOCK),
                            ssao_tile_count(rays.screen.height, SSAO_PLANE_BLOCK)};
  const std::vector<int> tiles = d_tiles.read(), open = d_open.read();
  GuardedBuffer<int> d_ray_tiles(dev, tiles.size());
  kernels.run(RayTilesOp{op, Image::SurfaceTiles, Image::OpenBlocks, Image::RayTiles},
              {&d_tiles.buffer(), &d_open.buffer(), &d_ray_tiles.buffer()});
  std::vector<float> want(tiles.size());
  reference::rayTiles(op, std::vector<float>(tiles.begin(), tiles.end()).data(),
                      std::vector<float>(open.begin(), open.end()).data(), want.data());
  const std::vector<int> got = d_ray_tiles.read();
  EXPECT_TRUE(d_ray_tiles.intact()) << "write outside the ray tiles";
  for (size_t t = 0; t < got.size(); ++t)
    EXPECT_EQ(got[t], static_cast<int>(want[t])) << "tile " << t;
  return d_ray_tiles;
}

// Returns the fraction of the blocks the kernels found open.
double runRaycastCase(Device& dev, const ScreenParams& s, const SSAOSettings& settings,
                      const RayMarch& march, const std::vector<float>& depth) {
  const RaycastParams args = raycastParams(s, settings, march, 1234u);
  const RaycastTables tables = raycastTables(settings, march);
  Kernels kernels(dev);
  const size_t n = static_cast<size_t>(s.width) * s.height;
  const std::vector<glm::vec3> normals = referenceNormals(s, depth);
  const auto normals_planar = planarNormals(normals.data(), n);

  GuardedBuffer<float> d_depth(dev, n, depth.data());
  GuardedBuffer<float> d_normals(dev, 3 * n, normals_planar.data());
  GuardedBuffer<float> d_ao(dev, n);
  GuardedBuffer<int> d_tiles = deviceTiles(dev, kernels, s, d_depth);
  // The object widths only where the rays take the thin-occluder test.
  const bool thin = args.thin_width_scale > 0.0f;
  std::optional<GuardedBuffer<float>> d_widths;
  if (thin) d_widths.emplace(deviceWidths(dev, kernels, s, d_depth));
  GuardedBuffer<float> d_ray_depth = deviceRayDepth(dev, kernels, s, d_depth);
  GuardedBuffer<int> d_open =
      deviceOpenBlocks(dev, kernels, args, d_ray_depth, d_normals, rayDepthOf(s, depth), normals);
  GuardedBuffer<int> d_ray_tiles = deviceRayTiles(dev, kernels, args, d_tiles, d_open);
  kernels.run(RaycastOp{args, tables, Image::RayDepth, Image::Normals, Image::RayTiles,
                        thin ? Image::OccluderWidths : Image::None, Image::Ao},
              {&d_ray_depth.buffer(), &d_normals.buffer(), &d_ray_tiles.buffer(),
               thin ? &d_widths->buffer() : nullptr, &d_ao.buffer()});
  const auto got = d_ao.read();
  std::vector<float> want(n);
  reference::raycast(args, tables, rayDepthOf(s, depth).data(), normals.data(),
                     surfaceTilesOf(s, depth).data(),
                     thin ? referenceWidths(s, depth).data() : nullptr, want.data());

  EXPECT_TRUE(d_ao.intact()) << "write outside the output";
  // Ray decisions are thresholds on floats: a fused multiply-add or a division rounded
  // differently may flip one step of one ray. Allow that on a few pixels, by at most one ray's
  // weight, never more.
  const float one_ray = 1.0f / args.ray_count;
  size_t differing = 0;
  float worst = 0.0f;
  size_t out_of_range = 0, sky_not_open = 0;
  for (size_t i = 0; i < n; ++i) {
    out_of_range += !(got[i] >= 0.0f && got[i] <= 1.0f);
    const float err = std::fabs(got[i] - want[i]);
    if (err > 1e-5f) ++differing;
    worst = std::max(worst, err);
    sky_not_open += !(depth[i] > 0.0f && depth[i] < s.sky_depth) && got[i] != 1.0f;
  }
  EXPECT_EQ(out_of_range, 0u) << "pixels outside [0, 1]";
  EXPECT_EQ(sky_not_open, 0u) << "sky pixels not 1";
  EXPECT_LE(differing, n / 500 + 1) << "of " << n << " pixels differ";
  // One flipped ray moves B * v^C by at most B * max(1, C) / ray_count.
  EXPECT_LE(worst, one_ray * settings.Brightness * std::max(1.0f, settings.Contrast) + 1e-5f);
  // A block found open holds no pixel the reference finds any ray of blocked.
  const std::vector<int> open = d_open.read();
  const int blocks_x = ssao_tile_count(s.width, SSAO_PLANE_BLOCK);
  size_t wrong = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const size_t i = static_cast<size_t>(y) * s.width + x;
      const bool surface = depth[i] > 0.0f && depth[i] < s.sky_depth;
      if (open[(y / SSAO_PLANE_BLOCK) * blocks_x + x / SSAO_PLANE_BLOCK] && surface &&
          want[i] != tables.tone[0])
        ++wrong;
    }
  EXPECT_EQ(wrong, 0u) << "pixels of open blocks have a blocked ray";
  return static_cast<double>(std::count(open.begin(), open.end(), 1)) / open.size();
}

TEST_P(KernelVsReference, RaycastNeutral) {
  runRaycastCase(testDevice(), testScreen(w(), h()), neutralSSAOSettings(1.0f),
                 rayMarchFor(ConfigVars{}), structuredRandomDepth(w(), h(), 3));
}

// The orthographic variant (ORTHOGRAPHIC: its own projection and tangent-plane test), with the
// detail path's thin-occluder test on (the widths are in world units there too).
TEST_P(KernelVsReference, RaycastOrthographic) {
  const ScreenParams s = orthographicScreen(w(), h());
  runRaycastCase(testDevice(), s, neutralSSAOSettings(1.0f), rayMarchFor(ConfigVars{}),
                 structuredRandomDepth(w(), h(), 5));
  ConfigVars hq;
  hq.r_ssao_method = SSM_HQ;
  runRaycastCase(testDevice(), s, neutralSSAOSettings(1.0f), rayMarchFor(hq),
                 skyWithIslands(w(), h(), 19));
}

// A floor seen from above, a wall standing on it and sky above the horizon (testScreen's
// camera): open areas, a crease and a silhouette.
std::vector<float> floorAndWall(const ScreenParams& s) {
  std::vector<float> depth(static_cast<size_t>(s.width) * s.height, 0.0f);
  const glm::vec3 floor_n = glm::normalize(glm::vec3(0.0f, 1.0f, 0.25f));
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const glm::vec3 ray((2.0f * (x + 0.5f) / s.width - 1.0f) * s.scale_x,
                          (1.0f - 2.0f * (y + 0.5f) / s.height) * s.scale_y, -1.0f);
      const float floor_d = -1.5f / glm::dot(floor_n, ray);  // the plane dot(n, v) = -1.5
      const float wall_d = 6.0f;                             // a wall facing the camera
      float d = floor_d > 0.0f ? floor_d : 0.0f;
      if (x > s.width / 2 && (d == 0.0f || d > wall_d)) d = wall_d;
      depth[static_cast<size_t>(y) * s.width + x] = d;
    }
  return depth;
}

// Where no ray can be blocked, whole blocks skip the sampling (open_blocks.cl), and the AO is
// still the reference's everywhere: open blocks are found on the floor and on the wall, away
// from the crease between them.
TEST(OpenBlocks, SkipOnlyWhereNoRayIsBlocked) {
  const ScreenParams s = testScreen(320, 192);
  for (const auto* preset : {"default", "hq"}) {
    SCOPED_TRACE(preset);
    ConfigVars vars;
    if (std::string(preset) == "hq") vars.r_ssao_method = SSM_HQ;
    const double open = runRaycastCase(testDevice(), s, neutralSSAOSettings(0.5f),
                                       rayMarchFor(vars), floorAndWall(s));
    EXPECT_GT(open, 0.2) << "of the blocks open";
    EXPECT_LT(open, 0.95) << "of the blocks open: the crease is not";
  }
}

// Most work-groups lie within tiles of sky and skip their work; the islands of surface in the
// others must come out as if every group had worked.
TEST_P(KernelVsReference, RaycastSkyWithIslands) {
  runRaycastCase(testDevice(), testScreen(w(), h()), neutralSSAOSettings(1.0f),
                 rayMarchFor(ConfigVars{}), skyWithIslands(w(), h(), 23));
}

// A work-group skips its work only where it lies within one tile (cl/tiles.h); a shape that
// does not divide the tile works everywhere. Either way the AO is the reference's.
TEST(SurfaceTiles, AnyWorkGroupShapeGivesTheReferencesAo) {
  const char* selector = std::getenv("SSAO_DEVICE");
  const char* before = std::getenv("SSAO_LOCAL_SIZE");
  const std::string saved = before ? before : "";
  for (const char* shape : {"32x2", "128x8", "48x3"}) {
    setenv("SSAO_LOCAL_SIZE", shape, 1);
    Device dev(selector ? selector : "");
    if (saved.empty())
      unsetenv("SSAO_LOCAL_SIZE");
    else
      setenv("SSAO_LOCAL_SIZE", saved.c_str(), 1);
    SCOPED_TRACE(shape);
    runRaycastCase(dev, testScreen(333, 177), neutralSSAOSettings(1.0f), rayMarchFor(ConfigVars{}),
                   skyWithIslands(333, 177, 37));
  }
}

// SSM_HQ's rays with the thin-occluder test and their near steps (the nearest blocking step may
// be a near one), then with the most near steps a ray may take.
TEST_P(KernelVsReference, RaycastThinOccluders) {
  ConfigVars hq;
  hq.r_ssao_method = SSM_HQ;
  const RayMarch march = rayMarchFor(hq);
  ASSERT_GT(march.thin_width_scale, 0.0f);
  runRaycastCase(testDevice(), testScreen(w(), h()), neutralSSAOSettings(1.0f), march,
                 structuredRandomDepth(w(), h(), 41));
  hq.r_ssao_near_step_count = 4;
  ASSERT_EQ(rayMarchFor(hq).near_step_count, 4);
  runRaycastCase(testDevice(), testScreen(w(), h()), neutralSSAOSettings(1.0f), rayMarchFor(hq),
                 structuredRandomDepth(w(), h(), 43));
}

TEST_P(KernelVsReference, OccluderWidths) {
  Device& dev = testDevice();
  Kernels kernels(dev);
  for (const bool ortho : {false, true}) {
    ScreenParams s = testScreen(w(), h());
    s.ortho = ortho;
    const auto depth = structuredRandomDepth(w(), h(), 43);
    GuardedBuffer<float> d_depth(dev, n(), depth.data());
    GuardedBuffer<float> d_widths = deviceWidths(dev, kernels, s, d_depth);
    EXPECT_TRUE(d_widths.intact()) << "write outside the widths";
    const auto got = d_widths.read();
    const auto want = referenceWidths(s, depth);
    for (size_t i = 0; i < n(); ++i)
      ASSERT_NEAR(got[i], want[i], 1e-6f * want[i]) << "pixel " << i << (ortho ? " ortho" : "");
  }
}

TEST_P(KernelVsReference, RayDepth) {
  Device& dev = testDevice();
  Kernels kernels(dev);
  const ScreenParams s = testScreen(w(), h());
  auto depth = skyWithIslands(w(), h(), 37);
  // Depths that are no surface: NaN, infinity, zero, negative, at the sky threshold.
  const float odd[] = {NAN, INFINITY, 0.0f, -2.0f, s.sky_depth};
  for (size_t i = 0; i < std::size(odd); ++i) depth[(i * 7919) % n()] = odd[i];
  GuardedBuffer<float> d_depth(dev, n(), depth.data());
  GuardedBuffer<float> d_ray_depth = deviceRayDepth(dev, kernels, s, d_depth);
  EXPECT_TRUE(d_ray_depth.intact()) << "write outside the ray depth";
  const auto got = d_ray_depth.read();
  const auto want = rayDepthOf(s, depth);
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i], want[i]) << "value " << i;
  // On the border and on the sky: +infinity; elsewhere the depth.
  for (int y = -1; y <= h(); ++y)
    for (int x = -1; x <= w(); ++x) {
      const bool on_image = x >= 0 && x < w() && y >= 0 && y < h();
      const float d = on_image ? depth[y * w() + x] : 0.0f;
      ASSERT_EQ(got[SSAO_RAY_DEPTH_INDEX(x, y, w())],
                on_image && d > 0.0f && d < s.sky_depth ? d : INFINITY)
          << x << "," << y;
    }
}

TEST_P(KernelVsReference, SurfaceTiles) {
  Device& dev = testDevice();
  Kernels kernels(dev);
  const ScreenParams s = testScreen(w(), h());
  for (const auto& depth : {skyWithIslands(w(), h(), 29), structuredRandomDepth(w(), h(), 31)}) {
    GuardedBuffer<float> d_depth(dev, n(), depth.data());
    GuardedBuffer<int> d_tiles = deviceTiles(dev, kernels, s, d_depth);
    EXPECT_TRUE(d_tiles.intact()) << "write outside the tiles";
    const std::vector<float> want = surfaceTilesOf(s, depth);
    const std::vector<int> got = d_tiles.read();
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], want[i] != 0.0f ? 1 : 0) << i;
  }
}

TEST_P(KernelVsReference, RaycastTiled) {
  ConfigVars optimized;
  optimized.r_optimized_ssao = 1;
  runRaycastCase(testDevice(), testScreen(w(), h()), neutralSSAOSettings(1.0f),
                 rayMarchFor(optimized), structuredRandomDepth(w(), h(), 3));
}

TEST_P(KernelVsReference, RaycastToneAndExpansion) {
  SSAOSettings st = neutralSSAOSettings(1.0f);
  st.Brightness = 1.3f;
  st.Contrast = 2.0f;
  st.DepthRange = 0.6f;
  st.RadiusExpandStart = 5.0f;
  st.RadiusExpandCoef = 0.2f;
  runRaycastCase(testDevice(), testScreen(w(), h()), st, {12, 5, 0.5f, 0.02f, 1e-3f},
                 structuredRandomDepth(w(), h(), 3));
}

TEST_P(KernelVsReference, DetailPath) {
  Device& dev = testDevice();
  Kernels kernels(dev);
  const ScreenParams s = testScreen(w(), h());
  // Sky with islands on odd heights: work-groups of sky skip the pass, the others do not.
  const auto depth = h() % 2 ? skyWithIslands(w(), h(), 13) : structuredRandomDepth(w(), h(), 13);
  const std::vector<glm::vec3> normals = referenceNormals(s, depth);
  const auto normals_planar = planarNormals(normals.data(), n());
  std::vector<float> base(n());
  for (size_t i = 0; i < n(); ++i) base[i] = 0.5f + 0.5f * static_cast<float>(i % 7) / 6.0f;
  SSAOSettings st = kHQSSAOSettings;
  st.DetailStrength = 0.8f;
  st.DetailFadeOut = 0.1f;  // fades out between depth 0 and 10: spans the test depths
  ConfigVars hq;
  hq.r_ssao_method = SSM_HQ;
  hq.r_optimized_ssao = GetParam().width % 2;  // the tiled variant on odd widths
  const RayMarch march = detailRayMarchFor(hq);
  const DetailParams args = detailParams(s, st, march, 99u);
  const DetailTables tables = detailTables(march);

  GuardedBuffer<float> d_depth(dev, n(), depth.data());
  GuardedBuffer<float> d_normals(dev, 3 * n(), normals_planar.data());
  GuardedBuffer<float> d_ao(dev, n(), base.data());
  GuardedBuffer<int> d_tiles = deviceTiles(dev, kernels, s, d_depth);
  ASSERT_GT(args.rays.thin_width_scale, 0.0f) << "SSM_HQ's detail rays take the thin-occluder test";
  GuardedBuffer<float> d_widths = deviceWidths(dev, kernels, s, d_depth);
  GuardedBuffer<float> d_ray_depth = deviceRayDepth(dev, kernels, s, d_depth);
  GuardedBuffer<int> d_open = deviceOpenBlocks(dev, kernels, args.rays, d_ray_depth, d_normals,
                                               rayDepthOf(s, depth), normals);
  GuardedBuffer<int> d_ray_tiles = deviceRayTiles(dev, kernels, args.rays, d_tiles, d_open);
  kernels.run(DetailOp{args, tables, Image::RayDepth, Image::Normals, Image::DetailRayTiles,
                       Image::OccluderWidths, Image::Ao},
              {&d_ray_depth.buffer(), &d_normals.buffer(), &d_ray_tiles.buffer(),
               &d_widths.buffer(), &d_ao.buffer()});
  const auto got = d_ao.read();
  std::vector<float> want = base;
  reference::detail(args, tables, rayDepthOf(s, depth).data(), normals.data(),
                    surfaceTilesOf(s, depth).data(), referenceWidths(s, depth).data(), want.data());
  EXPECT_TRUE(d_ao.intact());
  // As for the base pass: a flipped ray changes the factor by strength / ray_count at most.
  const float one_ray = args.strength / args.rays.ray_count;
  size_t differing = 0;
  for (size_t i = 0; i < n(); ++i) {
    ASSERT_TRUE(got[i] >= 0.0f && got[i] <= 1.0f) << i;
    const float err = std::fabs(got[i] - want[i]);
    if (err > 1e-5f) ++differing;
    ASSERT_LE(err, one_ray + 1e-5f) << i;
  }
  EXPECT_LE(differing, n() / 500 + 1);
}

// Every quality, tiled or not, for a perspective camera; the orthographic variant (its own
// build, ORTHOGRAPHIC) at one quality.
TEST_P(KernelVsReference, GtaoEveryQualityAndTiled) {
  Device& dev = testDevice();
  Kernels kernels(dev);
  const auto depth = h() % 2 ? skyWithIslands(w(), h(), 17) : structuredRandomDepth(w(), h(), 17);
  ConfigVars vars;
  vars.r_ssao_method = SSM_GTAO;
  for (int quality = 0; quality <= kGtaoQualityCount; ++quality) {
    const bool ortho = quality == kGtaoQualityCount;
    const ScreenParams s = ortho ? orthographicScreen(w(), h()) : testScreen(w(), h());
    const std::vector<glm::vec3> normals = referenceNormals(s, depth);
    const auto normals_planar = planarNormals(normals.data(), n());
    for (const bool tiled : {false, true}) {
      vars.r_gtao_quality = ortho ? 1 : quality;
      SSAOSettings st = neutralSSAOSettings(1.0f);
      st.Contrast = tiled ? 1.5f : 1.0f;  // the interpolated tone table, off its identity
      const HorizonSearch search = horizonSearchFor(vars);
      const GtaoParams args = gtaoParams(s, st, search, tiled, 7u);
      const GtaoTables tables = gtaoTables(st, search);
      GuardedBuffer<float> d_depth(dev, n(), depth.data());
      GuardedBuffer<float> d_normals(dev, 3 * n(), normals_planar.data());
      GuardedBuffer<float> d_ao(dev, n());
      GuardedBuffer<int> d_tiles = deviceTiles(dev, kernels, s, d_depth);
      GuardedBuffer<float> d_ray_depth = deviceRayDepth(dev, kernels, s, d_depth);
      kernels.run(
          GtaoOp{args, tables, Image::RayDepth, Image::Normals, Image::SurfaceTiles, Image::Ao},
          {&d_ray_depth.buffer(), &d_normals.buffer(), &d_tiles.buffer(), &d_ao.buffer()});
      const auto got = d_ao.read();
      std::vector<float> want(n());
      reference::gtao(args, tables, rayDepthOf(s, depth).data(), normals.data(),
                      surfaceTilesOf(s, depth).data(), want.data());
      EXPECT_TRUE(d_ao.intact());
      // Continuous in everything but the pixel a step lands on: a step on a pixel boundary may
      // snap to the other side on a few pixels. Elsewhere, float rounding.
      size_t differing = 0;
      double mean_abs = 0.0;
      for (size_t i = 0; i < n(); ++i) {
        ASSERT_TRUE(got[i] >= 0.0f && got[i] <= 1.0f) << "pixel " << i << " = " << got[i];
        if (!(depth[i] > 0.0f && depth[i] < s.sky_depth)) {
          ASSERT_EQ(got[i], 1.0f) << "sky pixel " << i;
        }
        const float err = std::fabs(got[i] - want[i]);
        if (err > 1e-3f) ++differing;
        mean_abs += err / n();
      }
      EXPECT_LE(differing, n() / 200 + 1) << "quality " << vars.r_gtao_quality << " tiled " << tiled
                                          << (ortho ? " orthographic" : "");
      EXPECT_LT(mean_abs, 2e-3) << "quality " << vars.r_gtao_quality << " tiled " << tiled
                                << (ortho ? " orthographic" : "");
    }
  }
}

TEST_P(KernelVsReference, BlurBothDirections) {
  Device& dev = testDevice();
  Kernels kernels(dev);
  const ScreenParams s = testScreen(w(), h());
  const auto depth = h() % 2 ? skyWithIslands(w(), h(), 5) : structuredRandomDepth(w(), h(), 5);
  const std::vector<glm::vec3> normals = referenceNormals(s, depth);
  const auto normals_planar = planarNormals(normals.data(), n());
  std::vector<float> ao(n());
  for (size_t i = 0; i < n(); ++i) ao[i] = static_cast<float>((i * 2654435761u) % 1000) / 999.0f;
  const std::vector<float> tiles = surfaceTilesOf(s, depth);
  for (const auto& [taps, strength, sensitivity, normal_tolerance] :
       {std::tuple{4, 1.0f, 40.0f, 0.6f}, std::tuple{1, 0.5f, 0.0f, 2.0f},
        std::tuple{16, 0.8f, 400.0f, 0.0f}}) {
    for (const int horizontal : {1, 0}) {
      SSAOSettings settings = kDefaultSSAOSettings;
      settings.BlurTapCount = taps;
      settings.BlurStrength = strength;
      settings.BlurDepthSensitivity = sensitivity;
      BlurParams args = blurParams(s, settings, horizontal);
      args.normal_tolerance = normal_tolerance;
      GuardedBuffer<float> d_ao(dev, n(), ao.data());
      GuardedBuffer<float> d_depth(dev, n(), depth.data());
      GuardedBuffer<float> d_normals(dev, 3 * n(), normals_planar.data());
      GuardedBuffer<float> d_out(dev, n());
      GuardedBuffer<int> d_tiles = deviceTiles(dev, kernels, s, d_depth);
      GuardedBuffer<float> d_ray_depth = deviceRayDepth(dev, kernels, s, d_depth);
      kernels.run(BlurOp{args, Image::Ao, Image::RayDepth, Image::Normals, Image::SurfaceTiles,
                         Image::AoScratch},
                  {&d_ao.buffer(), &d_ray_depth.buffer(), &d_normals.buffer(), &d_tiles.buffer(),
                   &d_out.buffer()});
      const auto got = d_out.read();
      std::vector<float> want(n());
      reference::blur(args, ao.data(), rayDepthOf(s, depth).data(), normals.data(), tiles.data(),
                      want.data());
      EXPECT_TRUE(d_out.intact());
      size_t bad = 0;
      for (size_t i = 0; i < n(); ++i)
        if (!(std::fabs(got[i] - want[i]) <= kBlurTolerance)) ++bad;
      EXPECT_EQ(bad, 0u) << "taps " << taps << (horizontal ? " horizontal" : " vertical");
    }
  }
}

// The blur's tiles (cl/blur_tiles.cl) against the reference, and what they rest on: a pass over
// the blur tiles alone writes what a pass over every surface tile writes.
TEST_P(KernelVsReference, BlurTilesSkipOnlyWhereTheBlurKeepsOne) {
  Device& dev = testDevice();
  Kernels kernels(dev);
  const ScreenParams s = testScreen(w(), h());
  const auto depth = h() % 2 ? skyWithIslands(w(), h(), 5) : structuredRandomDepth(w(), h(), 5);
  const std::vector<glm::vec3> normals = referenceNormals(s, depth);
  const auto normals_planar = planarNormals(normals.data(), n());
  // AO 1 (open) on the top third, within kOpen of 1 on the left half, shaded elsewhere.
  constexpr float kOpen = 1e-4f;
  std::vector<float> ao(n());
  for (int y = 0; y < h(); ++y)
    for (int x = 0; x < w(); ++x) {
      const size_t i = static_cast<size_t>(y) * w() + x;
      ao[i] = y < h() / 3   ? 1.0f
              : x < w() / 2 ? 1.0f - 0.5f * kOpen * static_cast<float>(i % 3)
                            : static_cast<float>((i * 2654435761u) % 1000) / 999.0f;
    }
  const std::vector<float> tiles = surfaceTilesOf(s, depth);
  const std::vector<float> ray_depth = rayDepthOf(s, depth);
  GuardedBuffer<float> d_ao(dev, n(), ao.data()), d_depth(dev, n(), depth.data());
  GuardedBuffer<float> d_normals(dev, 3 * n(), normals_planar.data());
  GuardedBuffer<int> d_tiles = deviceTiles(dev, kernels, s, d_depth);
  GuardedBuffer<float> d_ray_depth = deviceRayDepth(dev, kernels, s, d_depth);
  size_t skipped = 0;
  for (const auto& [taps, tolerance] :
       {std::pair{1, 0.0f}, std::pair{4, 0.0f}, std::pair{4, kOpen}, std::pair{16, kOpen}}) {
    for (const int horizontal : {1, 0}) {
      SSAOSettings settings = kDefaultSSAOSettings;
      settings.BlurTapCount = taps;
      const BlurParams args = blurParams(s, settings, horizontal);
      const BlurTilesParams tp = blurTilesParams(args);
      const ShadedTilesParams sp{tp.tiles, tolerance};
      const std::string where = "taps " + std::to_string(taps) + (horizontal ? " h" : " v") +
                                " tolerance " + std::to_string(tolerance);
      GuardedBuffer<int> d_shaded(dev, tiles.size()), d_blur_tiles(dev, tiles.size());
      kernels.run(ShadedTilesOp{sp, Image::Ao, Image::ShadedTiles},
                  {&d_ao.buffer(), &d_shaded.buffer()});
      kernels.run(BlurTilesOp{tp, Image::SurfaceTiles, Image::ShadedTiles, Image::BlurTiles},
                  {&d_tiles.buffer(), &d_shaded.buffer(), &d_blur_tiles.buffer()});
      std::vector<float> shaded(tiles.size()), blur_tiles(tiles.size());
      reference::shadedTiles(sp, ao.data(), shaded.data());
      reference::blurTiles(tp, tiles.data(), shaded.data(), blur_tiles.data());
      const std::vector<int> got_shaded = d_shaded.read(), got_blur = d_blur_tiles.read();
      EXPECT_TRUE(d_shaded.intact() && d_blur_tiles.intact()) << where;
      for (size_t t = 0; t < tiles.size(); ++t) {
        ASSERT_EQ(got_shaded[t], static_cast<int>(shaded[t])) << where << " tile " << t;
        ASSERT_EQ(got_blur[t], static_cast<int>(blur_tiles[t])) << where << " tile " << t;
        skipped += tiles[t] != 0.0f && blur_tiles[t] == 0.0f;
      }
      // The pass over the blur tiles against the pass over every surface tile: the same floats
      // with a tolerance of 0, within the tolerance else.
      auto expectSame = [&](const std::vector<float>& all, const std::vector<float>& some,
                            const char* which) {
        size_t bad = 0;
        for (size_t i = 0; i < n(); ++i)
          bad += tolerance == 0.0f ? std::memcmp(&all[i], &some[i], sizeof(float)) != 0
                                   : !(std::fabs(some[i] - all[i]) <= tolerance);
        EXPECT_EQ(bad, 0u) << where << " " << which;
      };
      auto deviceBlur = [&](GuardedBuffer<int>& d_which) {
        GuardedBuffer<float> d_out(dev, n());
        kernels.run(BlurOp{args, Image::Ao, Image::RayDepth, Image::Normals, Image::SurfaceTiles,
                           Image::AoScratch},
                    {&d_ao.buffer(), &d_ray_depth.buffer(), &d_normals.buffer(), &d_which.buffer(),
                     &d_out.buffer()});
        return d_out.read();
      };
      expectSame(deviceBlur(d_tiles), deviceBlur(d_blur_tiles), "device");
      std::vector<float> want_all(n()), want_some(n());
      reference::blur(args, ao.data(), ray_depth.data(), normals.data(), tiles.data(),
                      want_all.data());
      reference::blur(args, ao.data(), ray_depth.data(), normals.data(), blur_tiles.data(),
                      want_some.data());
      expectSame(want_all, want_some, "reference");
    }
  }
  // Where whole tiles of the open parts fit, some are skipped.
  if (w() >= 64 && h() >= 32) {
    EXPECT_GT(skipped, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, KernelVsReference,
                         // 256 x 10: a row of whole work-groups (EXACT_WIDTH), several of them.
                         ::testing::Values(Size{1, 1}, Size{7, 5}, Size{2, 1}, Size{1, 9},
                                           Size{64, 32}, Size{256, 10}, Size{333, 177},
                                           Size{1921, 1081}),
                         [](const auto& info) {
                           return std::to_string(info.param.width) + "x" +
                                  std::to_string(info.param.height);
                         });

}  // namespace
}  // namespace ssao::testing

namespace ssao::testing {
namespace {

class ResampleVsReference : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(ResampleVsReference, DownsampleAndUpsample) {
  const auto [w, h] = GetParam();
  const size_t n = static_cast<size_t>(w) * h;
  Device& dev = testDevice();
  Kernels kernels(dev);
  const ScreenParams full = testScreen(w, h), half = halfScreen(full);
  const size_t m = static_cast<size_t>(half.width) * half.height;
  ASSERT_EQ(half.width, (w + 1) / 2);
  ASSERT_EQ(half.height, (h + 1) / 2);
  const auto depth = structuredRandomDepth(w, h, 21);
  const auto normals = randomNormals(w, h, 22);
  const auto normals_planar = planarNormals(normals.data(), n);

  GuardedBuffer<float> d_depth(dev, n, depth.data()), d_normals(dev, 3 * n, normals_planar.data());
  GuardedBuffer<float> d_half_depth(dev, m), d_half_normals(dev, 3 * m);
  const ResampleParams down = resampleParams(full, true), up = resampleParams(full, false);
  kernels.run(
      DownsampleOp{down, Image::Depth, Image::NormalsIn, Image::HalfDepth, Image::HalfNormalsIn},
      {&d_depth.buffer(), &d_normals.buffer(), &d_half_depth.buffer(), &d_half_normals.buffer()});
  std::vector<float> want_depth(m);
  std::vector<glm::vec3> want_normals(m);
  reference::downsample(down, depth.data(), normals.data(), want_depth.data(), want_normals.data());
  const auto got_depth = d_half_depth.read();
  const auto got_normals = interleavedNormals(d_half_normals.read());
  EXPECT_TRUE(d_half_depth.intact() && d_half_normals.intact());
  for (size_t i = 0; i < m; ++i) {
    // A selection, not arithmetic: bit-identical (NaN included).
    ASSERT_EQ(std::memcmp(&got_depth[i], &want_depth[i], sizeof(float)), 0) << i;
    ASSERT_EQ(std::memcmp(&got_normals[i], &want_normals[i], sizeof(glm::vec3)), 0) << i;
  }

  std::vector<float> half_ao(m);
  for (size_t i = 0; i < m; ++i) half_ao[i] = static_cast<float>((i * 40503u) % 997) / 996.0f;
  GuardedBuffer<float> d_half_ao(dev, m, half_ao.data()), d_ao(dev, n);
  kernels.run(UpsampleOp{up, Image::HalfAo, Image::HalfDepth, Image::Depth, Image::Ao},
              {&d_half_ao.buffer(), &d_half_depth.buffer(), &d_depth.buffer(), &d_ao.buffer()});
  std::vector<float> want_ao(n);
  reference::upsample(up, half_ao.data(), want_depth.data(), depth.data(), want_ao.data());
  const auto got_ao = d_ao.read();
  EXPECT_TRUE(d_ao.intact());
  for (size_t i = 0; i < n; ++i) {
    ASSERT_TRUE(got_ao[i] >= 0.0f && got_ao[i] <= 1.0f) << i;
    ASSERT_NEAR(got_ao[i], want_ao[i], 1e-5f) << i;
  }
}

TEST_P(ResampleVsReference, CombineTerrain) {
  const auto [w, h] = GetParam();
  const size_t n = static_cast<size_t>(w) * h;
  Device& dev = testDevice();
  Kernels kernels(dev);
  const ScreenParams s = testScreen(w, h);
  const ScreenParams half = halfScreen(s);
  const size_t half_n = static_cast<size_t>(half.width) * half.height;
  const auto terrain = structuredRandomDepth(w, h, 31);
  std::vector<float> depth = terrain;
  for (size_t i = 0; i < n; i += 5) depth[i] = terrain[i] * 0.5f;  // an object in front
  // The smoothed terrain at half resolution: a little off the full pixel it stands for, some
  // samples on the sky (left out).
  std::vector<float> smooth(half_n);
  for (int y = 0; y < half.height; ++y)
    for (int x = 0; x < half.width; ++x) {
      const size_t i = static_cast<size_t>(y) * half.width + x;
      smooth[i] = terrain[static_cast<size_t>(2 * y) * w + 2 * x] * (i % 7 == 3 ? 1.05f : 1.01f);
      if (i % 11 == 5) smooth[i] = kDefaultSkyDepth;
    }
  const auto normals = randomNormals(w, h, 32);
  const auto normals_planar = planarNormals(normals.data(), n);
  GuardedBuffer<float> d_depth(dev, n, depth.data()), d_terrain(dev, n, terrain.data());
  GuardedBuffer<float> d_smooth(dev, half_n, smooth.data()), d_out(dev, n);
  GuardedBuffer<float> d_normals(dev, 3 * n, normals_planar.data());
  const CombineTerrainParams args = combineTerrainParams(s, true);
  kernels.run(CombineTerrainOp{args, Image::Depth, Image::Terrain, Image::TerrainSmooth,
                               Image::Combined, Image::NormalsIn},
              {&d_depth.buffer(), &d_terrain.buffer(), &d_smooth.buffer(), &d_out.buffer(),
               &d_normals.buffer()});
  std::vector<float> want(n);
  std::vector<glm::vec3> want_normals = normals;
  reference::combineTerrain(args, depth.data(), terrain.data(), smooth.data(), want.data(),
                            want_normals.data());
  const auto got = d_out.read();
  const auto got_normals = interleavedNormals(d_normals.read());
  EXPECT_TRUE(d_out.intact() && d_normals.intact() && d_smooth.intact());
  for (size_t i = 0; i < n; ++i) {
    // Up to four reciprocals blended and inverted: OpenCL C divisions may be off by 2.5 ulp.
    if (std::memcmp(&got[i], &want[i], sizeof(float)) != 0) {
      ASSERT_NEAR(got[i], want[i], 1e-5f * std::fabs(want[i])) << i;
    }
    ASSERT_EQ(std::isnan(got_normals[i].x), std::isnan(want_normals[i].x)) << i;
  }
}

TEST_P(ResampleVsReference, TerrainDownsample) {
  const auto [w, h] = GetParam();
  Device& dev = testDevice();
  Kernels kernels(dev);
  const ResampleParams args = resampleParams(testScreen(w, h), false);
  const size_t n = static_cast<size_t>(w) * h;
  const size_t half_n = static_cast<size_t>(args.half_width) * args.half_height;
  const auto terrain = structuredRandomDepth(w, h, 43);
  GuardedBuffer<float> d_in(dev, n, terrain.data()), d_out(dev, half_n);
  kernels.run(TerrainDownsampleOp{args, Image::Terrain, Image::HalfTerrain},
              {&d_in.buffer(), &d_out.buffer()});
  std::vector<float> want(half_n);
  reference::terrainDownsample(args, terrain.data(), want.data());
  const auto got = d_out.read();
  EXPECT_TRUE(d_out.intact());
  for (size_t i = 0; i < half_n; ++i)
    ASSERT_EQ(std::memcmp(&got[i], &want[i], sizeof(float)), 0) << i;
  // Half pixel (x, y) is full pixel (2x, 2y).
  EXPECT_EQ(
      want.back(),
      terrain[static_cast<size_t>(2 * (args.half_height - 1)) * w + 2 * (args.half_width - 1)]);
}

TEST_P(ResampleVsReference, TerrainBlurBothDirections) {
  const auto [w, h] = GetParam();
  Device& dev = testDevice();
  Kernels kernels(dev);
  const ScreenParams s = testScreen(w, h);
  // Both passes work at half resolution.
  const ScreenParams half = halfScreen(s);
  const size_t half_n = static_cast<size_t>(half.width) * half.height;
  const auto terrain = structuredRandomDepth(half.width, half.height, 41);
  // Radii whose taps all fall on the centre pixel, and that spread them over many pixels.
  for (const float radius : {0.01f, 2.0f}) {
    for (const bool horizontal : {true, false}) {
      const TerrainBlurParams args = terrainBlurParams(s, radius, horizontal);
      GuardedBuffer<float> d_in(dev, half_n, terrain.data()), d_out(dev, half_n);
      kernels.run(TerrainBlurOp{args, Image::HalfTerrain, Image::TerrainScratch},
                  {&d_in.buffer(), &d_out.buffer()});
      std::vector<float> want(half_n);
      reference::terrainBlur(args, terrain.data(), want.data());
      const auto got = d_out.read();
      EXPECT_TRUE(d_out.intact());
      size_t bad = 0;
      for (size_t i = 0; i < half_n; ++i) {
        const bool same_bits = std::memcmp(&got[i], &want[i], sizeof(float)) == 0;
        // A weighted mean of 17 reciprocals, inverted: OpenCL C divisions may be off by 2.5 ulp
        // and contracted into fused operations; the worst seen is 4e-5 relative. Beyond that,
        // a pair of taps whose keep test sits on its threshold may flip: 2 pixels in 2 million
        // seen, bounded below at 1 in 10000.
        if (!same_bits && !(std::fabs(got[i] - want[i]) <= 1e-4f * std::fabs(want[i]))) ++bad;
      }
      EXPECT_LE(bad, half_n / 10000)
          << "radius " << radius << (horizontal ? " horizontal" : " vertical");
    }
  }
}

// The AO blur along the terrain, pass by pass: its half-resolution images, both 1-D passes and
// the change added back, each from the reference's input of the pass before.
TEST_P(ResampleVsReference, TerrainAoBlur) {
  const auto [w, h] = GetParam();
  Device& dev = testDevice();
  Kernels kernels(dev);
  const ScreenParams s = testScreen(w, h);
  const ScreenParams half = halfScreen(s);
  const size_t n = static_cast<size_t>(w) * h;
  const size_t half_n = static_cast<size_t>(half.width) * half.height;
  // The terrain (with sky and invalid depths), objects in front of it, and a noisy AO.
  const auto terrain = structuredRandomDepth(w, h, 51);
  std::vector<float> depth = terrain, ao(n);
  std::mt19937 rng(52);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (size_t i = 0; i < n; ++i) {
    if ((i / 3) % 7 == 2) depth[i] = terrain[i] * 0.6f;
    ao[i] = unit(rng);
  }
  // Radii whose taps all weigh nothing, and that reach the farthest tap.
  for (const float radius : {0.001f, 3.0f}) {
    const TerrainAoParams ph = terrainAoParams(s, radius, true);
    const TerrainAoParams pv = terrainAoParams(s, radius, false);
    GuardedBuffer<float> d_depth(dev, n, depth.data()), d_terrain(dev, n, terrain.data());
    GuardedBuffer<float> d_ao(dev, n, ao.data());
    GuardedBuffer<float> d_geometry(dev, half_n), d_half_ao(dev, half_n);
    kernels.run(TerrainAoDownOp{ph, Image::Depth, Image::Terrain, Image::Ao, Image::TerrainGeometry,
                                Image::TerrainAo},
                {&d_depth.buffer(), &d_terrain.buffer(), &d_ao.buffer(), &d_geometry.buffer(),
                 &d_half_ao.buffer()});
    std::vector<float> geometry(half_n), half_ao(half_n);
    reference::terrainAoDown(ph, depth.data(), terrain.data(), ao.data(), geometry.data(),
                             half_ao.data());
    const auto got_geometry = d_geometry.read(), got_half_ao = d_half_ao.read();
    EXPECT_TRUE(d_geometry.intact() && d_half_ao.intact());
    ASSERT_EQ(std::memcmp(got_geometry.data(), geometry.data(), half_n * sizeof(float)), 0);
    ASSERT_EQ(got_half_ao, half_ao);

    // Weighted means of up to 21 taps. Where a near object shortens the radius, the weights are
    // steep in the taps' distances, and fused multiply-adds move a few of them: 18 pixels in
    // 520 000 differ by more than 1e-5, none by more than 3e-5.
    constexpr float kAoTolerance = 1e-4f;
    GuardedBuffer<float> d_geo(dev, half_n, geometry.data()), d_base(dev, half_n, half_ao.data());
    GuardedBuffer<float> d_h(dev, half_n), d_change(dev, half_n);
    kernels.run(TerrainAoBlurOp{ph, Image::TerrainGeometry, Image::TerrainAo, Image::TerrainAo,
                                Image::TerrainAoScratch},
                {&d_geo.buffer(), &d_base.buffer(), &d_base.buffer(), &d_h.buffer()});
    std::vector<float> blurred_h(half_n), change(half_n);
    reference::terrainAoBlur(ph, geometry.data(), half_ao.data(), half_ao.data(), blurred_h.data());
    const auto got_h = d_h.read();
    for (size_t i = 0; i < half_n; ++i) ASSERT_NEAR(got_h[i], blurred_h[i], kAoTolerance) << i;
    GuardedBuffer<float> d_h_in(dev, half_n, blurred_h.data());
    kernels.run(TerrainAoBlurOp{pv, Image::TerrainGeometry, Image::TerrainAoScratch,
                                Image::TerrainAo, Image::TerrainAoChange},
                {&d_geo.buffer(), &d_h_in.buffer(), &d_base.buffer(), &d_change.buffer()});
    reference::terrainAoBlur(pv, geometry.data(), blurred_h.data(), half_ao.data(), change.data());
    const auto got_change = d_change.read();
    EXPECT_TRUE(d_h.intact() && d_change.intact());
    size_t blurred = 0;
    for (size_t i = 0; i < half_n; ++i) {
      ASSERT_NEAR(got_change[i], change[i], change[i] < 1e29f ? kAoTolerance : 0.0f) << i;
      blurred += change[i] != 0.0f && change[i] < 1e29f;
    }
    if (radius > 1.0f && half_n > 100) {
      EXPECT_GT(blurred, half_n / 4);  // the wide radius blurs, on the terrain only
    }
    if (radius < 0.01f) {
      EXPECT_EQ(blurred, 0u);  // no tap within the radius: nothing changes
    }

    GuardedBuffer<float> d_change_in(dev, half_n, change.data()), d_out(dev, n);
    kernels.run(TerrainAoUpOp{ph, Image::Depth, Image::Terrain, Image::TerrainAoChange, Image::Ao,
                              Image::AoScratch},
                {&d_depth.buffer(), &d_terrain.buffer(), &d_change_in.buffer(), &d_ao.buffer(),
                 &d_out.buffer()});
    std::vector<float> want(n);
    reference::terrainAoUp(ph, depth.data(), terrain.data(), change.data(), ao.data(), want.data());
    const auto got = d_out.read();
    EXPECT_TRUE(d_out.intact());
    for (size_t i = 0; i < n; ++i) {
      ASSERT_NEAR(got[i], want[i], kAoTolerance) << i;
      ASSERT_GE(got[i], 0.0f);
      ASSERT_LE(got[i], 1.0f);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, ResampleVsReference,
                         // Odd and even widths: the resampling's columns come in pairs
                         // (ODD_WIDTH); 256 is a whole number of work-groups at half width.
                         ::testing::Values(std::pair{1, 1}, std::pair{2, 1}, std::pair{1, 2},
                                           std::pair{7, 5}, std::pair{64, 32}, std::pair{256, 10},
                                           std::pair{333, 177}, std::pair{334, 177},
                                           std::pair{1921, 1081}),
                         [](const auto& info) {
                           return std::to_string(info.param.first) + "x" +
                                  std::to_string(info.param.second);
                         });

}  // namespace
}  // namespace ssao::testing
