#pragma once
// The passes a frame is made of, one descriptor each: the kernel it runs (cl/FILE.cl, its entry
// point), its parameter struct (cl/params.h) and the constant tables the planner derived for it
// (frame/params.hpp), its images in the kernel's argument order with their roles, the kernel's
// build options and launch grid, and what it costs (the bench's roofline bounds). Both backends
// dispatch through the descriptor, and one OpenCL launcher enqueues any pass from it, so how a
// pass is launched is written here alone.
// Adding a pass: its kernel and C++ reference, an Op struct and a PassInfo below, one line in
// the reference backend's table, the planner's line, a test.
#include <cassert>
#include <string>
#include <tuple>
#include <type_traits>
#include <variant>
#include <vector>

#include "frame/images.hpp"
#include "frame/params.hpp"

namespace ssao {

struct KernelName {
  const char* file;   // cl/<file>.cl
  const char* entry;  // its __kernel function
};

// How a pass uses one of its images: read, written, or both (in place). An optional image
// (its own type: the reference takes it by pointer, the OpenCL launcher binds a dummy buffer
// for it) may be Image::None: an input the frame does not have, or (Update) normals a pass
// marks when the frame has them.
enum class Access { Read, Write, Update };
struct ImageUse {
  Image image;
  Access access;
};
struct OptionalImageUse : ImageUse {};
constexpr ImageUse in(Image i) {
  return {i, Access::Read};
}
constexpr ImageUse out(Image i) {
  return {i, Access::Write};
}
constexpr ImageUse inOut(Image i) {
  return {i, Access::Update};
}
constexpr OptionalImageUse optional(Image i, Access a = Access::Read) {
  return {{i, a}};
}

// Floats moved (neighbourhoods counted once: they stay in cache) and depth-buffer gathers; a
// pass without a model costs 0 of both.
struct PassCost {
  double floats = 0.0, gathers = 0.0;
};

inline double pixels(const ScreenParams& s) {
  return static_cast<double>(s.width) * s.height;
}
inline double pixels(int width, int height) {
  return static_cast<double>(width) * height;
}

// The pixels a kernel is launched over, one work-item each: its screen, the half-resolution
// screen of a ResampleParams or TerrainAoParams, or the full one. (The upsample's work-item
// writes the four full pixels of its half-resolution one.)
struct LaunchGrid {
  int width, height;
};
inline LaunchGrid gridOf(const ScreenParams& s) {
  return {s.width, s.height};
}
template <typename P>
LaunchGrid halfGrid(const P& p) {
  return {p.half_width, p.half_height};
}

// Build options (frame/passes.cpp): " -D NAME" where `on`; " -D NAME=value"; a list of floats
// as exact hexadecimal literals, which the kernel declares as a program-scope constant array
// that the compiler folds into its unrolled loops; and the ray casting's compile-time fields
// with its direction set (the base pass's and the detail path's).
std::string defineIf(const char* name, bool on);
std::string define(const char* name, int value);
std::string defineFloats(const char* name, const std::vector<float>& values);
std::string rayDefines(const RaycastParams& p, const std::vector<glm::vec4>& directions);

// A parameter's flag that says an optional image is bound (has_input, has_normals): checked
// against the image on every launch, since a kernel that believed it would read or write past
// the 3-float stand-in. Throws ssao::Error naming the pass when the two disagree.
bool boundFlag(int flag, Image image, const char* pass);

// The descriptor of each pass. Besides its kernel and images: defines(op), the kernel's build
// options (the parameters it needs at compile time, so that loops unroll: each value is one
// program variant, built once per process and cached on disk); grid(op); and, for a pass with
// tables, tableArguments(op), the tables the kernel reads from memory (the others are build
// options). The kernel takes its images, then its parameter struct, then those tables.
template <typename Op>
struct PassInfo;

struct LinearizeDepthOp {
  LinearizeDepthParams params;
  Image raw, depth;
};
template <>
struct PassInfo<LinearizeDepthOp> {
  static constexpr KernelName kernel{"depth", "ssao_linearize_depth"};
  static auto images(const LinearizeDepthOp& o) { return std::tuple(in(o.raw), out(o.depth)); }
  static std::string defines(const LinearizeDepthOp&) { return {}; }
  static LaunchGrid grid(const LinearizeDepthOp& o) { return gridOf(o.params.screen); }
  static PassCost cost(const LinearizeDepthOp& o) { return {2 * pixels(o.params.screen)}; }
};

struct NormalsOp {
  NormalsParams params;
  Image depth, normals_in, tiles, out;
};
template <>
struct PassInfo<NormalsOp> {
  static constexpr KernelName kernel{"normals", "ssao_normals"};
  static auto images(const NormalsOp& o) {
    return std::tuple(in(o.depth), optional(o.normals_in), in(o.tiles), out(o.out));
  }
  // Without HAS_INPUT the kernel does not read normals_in.
  static std::string defines(const NormalsOp& o) {
    return defineIf("HAS_INPUT", boundFlag(o.params.has_input, o.normals_in, "normals"));
  }
  static LaunchGrid grid(const NormalsOp& o) { return gridOf(o.params.screen); }
  static PassCost cost(const NormalsOp& o) { return {7 * pixels(o.params.screen)}; }
};

struct SurfaceTilesOp {
  SurfaceTilesParams params;
  Image depth, tiles;
};
template <>
struct PassInfo<SurfaceTilesOp> {
  static constexpr KernelName kernel{"tiles", "ssao_surface_tiles"};
  static auto images(const SurfaceTilesOp& o) { return std::tuple(in(o.depth), out(o.tiles)); }
  static std::string defines(const SurfaceTilesOp&) { return {}; }
  static LaunchGrid grid(const SurfaceTilesOp& o) { return {o.params.tiles_x, o.params.tiles_y}; }
  static PassCost cost(const SurfaceTilesOp& o) { return {pixels(o.params.screen)}; }
};

struct OccluderWidthOp {
  OccluderWidthParams params;
  Image depth, widths;
};
template <>
struct PassInfo<OccluderWidthOp> {
  static constexpr KernelName kernel{"widths", "ssao_occluder_widths"};
  static auto images(const OccluderWidthOp& o) { return std::tuple(in(o.depth), out(o.widths)); }
  static std::string defines(const OccluderWidthOp&) { return {}; }
  static LaunchGrid grid(const OccluderWidthOp& o) { return gridOf(o.params.screen); }
  static PassCost cost(const OccluderWidthOp& o) { return {2 * pixels(o.params.screen)}; }
};

struct RayDepthOp {
  RayDepthParams params;
  Image depth, ray_depth;
};
template <>
struct PassInfo<RayDepthOp> {
  static constexpr KernelName kernel{"ray_depth", "ssao_ray_depth"};
  static auto images(const RayDepthOp& o) { return std::tuple(in(o.depth), out(o.ray_depth)); }
  static std::string defines(const RayDepthOp&) { return {}; }
  static LaunchGrid grid(const RayDepthOp& o) {  // the screen with its border
    return {SSAO_RAY_DEPTH_STRIDE(o.params.screen.width), o.params.screen.height + 2};
  }
  static PassCost cost(const RayDepthOp& o) { return {2 * pixels(o.params.screen)}; }
};

// The blocks' summaries, in two passes (cl/block_planes.cl): per column of each row of blocks,
// then per block.
struct PlaneColumnsOp {
  BlockPlanesParams params;
  Image ray_depth, normals, columns;
};
template <>
struct PassInfo<PlaneColumnsOp> {
  static constexpr KernelName kernel{"block_planes", "ssao_plane_columns"};
  static auto images(const PlaneColumnsOp& o) {
    return std::tuple(in(o.ray_depth), in(o.normals), out(o.columns));
  }
  static std::string defines(const PlaneColumnsOp&) { return {}; }
  static LaunchGrid grid(const PlaneColumnsOp& o) {
    return {o.params.screen.width, o.params.blocks_y};
  }
  static PassCost cost(const PlaneColumnsOp& o) {
    return {4 * pixels(o.params.screen) +
            SSAO_PLANE_COLUMN_CHANNELS * pixels(o.params.screen.width, o.params.blocks_y)};
  }
};

struct BlockPlanesOp {
  BlockPlanesParams params;
  Image ray_depth, normals, columns, planes;
};
template <>
struct PassInfo<BlockPlanesOp> {
  static constexpr KernelName kernel{"block_planes", "ssao_block_planes"};
  static auto images(const BlockPlanesOp& o) {
    return std::tuple(in(o.ray_depth), in(o.normals), in(o.columns), out(o.planes));
  }
  static std::string defines(const BlockPlanesOp&) { return {}; }
  static LaunchGrid grid(const BlockPlanesOp& o) { return {o.params.blocks_x, o.params.blocks_y}; }
  static PassCost cost(const BlockPlanesOp& o) {
    return {SSAO_PLANE_COLUMN_CHANNELS * pixels(o.params.screen.width, o.params.blocks_y)};
  }
};

// Which blocks the rays of one ray casting (base or detail) cannot find blocked
// (cl/open_blocks.cl).
struct OpenBlocksOp {
  OpenBlocksParams params;
  Image planes, open_blocks;
};
template <>
struct PassInfo<OpenBlocksOp> {
  static constexpr KernelName kernel{"open_blocks", "ssao_open_blocks"};
  static auto images(const OpenBlocksOp& o) { return std::tuple(in(o.planes), out(o.open_blocks)); }
  static std::string defines(const OpenBlocksOp&) { return {}; }
  static LaunchGrid grid(const OpenBlocksOp& o) { return {o.params.blocks_x, o.params.blocks_y}; }
  static PassCost cost(const OpenBlocksOp&) { return {}; }
};

// The tiles those rays sample: the surface tiles less the open blocks' (cl/open_blocks.cl).
struct RayTilesOp {
  OpenBlocksParams params;
  Image surface_tiles, open_blocks, ray_tiles;
};
template <>
struct PassInfo<RayTilesOp> {
  static constexpr KernelName kernel{"open_blocks", "ssao_ray_tiles"};
  static auto images(const RayTilesOp& o) {
    return std::tuple(in(o.surface_tiles), in(o.open_blocks), out(o.ray_tiles));
  }
  static std::string defines(const RayTilesOp&) { return {}; }
  static LaunchGrid grid(const RayTilesOp& o) {
    const ScreenParams& s = o.params.rays.screen;
    return {ssao_tile_count(s.width, SSAO_TILE_WIDTH), ssao_tile_count(s.height, SSAO_TILE_HEIGHT)};
  }
  static PassCost cost(const RayTilesOp&) { return {}; }
};

// The tiles of a blur pass's input holding an AO below 1, then the tiles the pass blurs:
// the surface tiles with such a tile within its reach (cl/blur_tiles.cl).
struct ShadedTilesOp {
  ShadedTilesParams params;
  Image ao, shaded;
};
template <>
struct PassInfo<ShadedTilesOp> {
  static constexpr KernelName kernel{"blur_tiles", "ssao_shaded_tiles"};
  static auto images(const ShadedTilesOp& o) { return std::tuple(in(o.ao), out(o.shaded)); }
  static std::string defines(const ShadedTilesOp&) { return {}; }
  static LaunchGrid grid(const ShadedTilesOp& o) {
    return {o.params.tiles.tiles_x, o.params.tiles.tiles_y};
  }
  static PassCost cost(const ShadedTilesOp& o) { return {pixels(o.params.tiles.screen)}; }
};

struct BlurTilesOp {
  BlurTilesParams params;
  Image surface_tiles, shaded, blur_tiles;
};
template <>
struct PassInfo<BlurTilesOp> {
  static constexpr KernelName kernel{"blur_tiles", "ssao_blur_tiles"};
  static auto images(const BlurTilesOp& o) {
    return std::tuple(in(o.surface_tiles), in(o.shaded), out(o.blur_tiles));
  }
  static std::string defines(const BlurTilesOp&) { return {}; }
  static LaunchGrid grid(const BlurTilesOp& o) {
    return {o.params.tiles.tiles_x, o.params.tiles.tiles_y};
  }
  static PassCost cost(const BlurTilesOp&) { return {}; }
};

// The normals, the ray casting, the horizon search and the blur read the surface tiles
// (SurfaceTilesOp) of their depth, to skip work-groups of sky.
struct RaycastOp {
  RaycastParams params;
  RaycastTables tables;
  Image ray_depth, normals, tiles, widths, ao;  // widths: OccluderWidthOp's, with thin_width_scale
};
template <>
struct PassInfo<RaycastOp> {
  static constexpr KernelName kernel{"raycast", "ssao_raycast"};
  static auto images(const RaycastOp& o) {
    return std::tuple(in(o.ray_depth), in(o.normals), in(o.tiles), optional(o.widths), out(o.ao));
  }
  static std::string defines(const RaycastOp& o) {
    boundFlag(o.params.thin_width_scale > 0.0f, o.widths, "raycast");
    return rayDefines(o.params, o.tables.directions);
  }
  static LaunchGrid grid(const RaycastOp& o) { return gridOf(o.params.screen); }
  static auto tableArguments(const RaycastOp& o) {
    assert(o.tables.tone.size() == static_cast<size_t>(o.params.ray_count) + 1);
    return std::tie(o.tables.tone);
  }
  static PassCost cost(const RaycastOp& o) {
    const RaycastParams& p = o.params;
    return {0.0, pixels(p.screen) * p.ray_count * (p.step_count + p.near_step_count)};
  }
};

struct GtaoOp {
  GtaoParams params;
  GtaoTables tables;
  Image ray_depth, normals, tiles, ao;
};
template <>
struct PassInfo<GtaoOp> {
  static constexpr KernelName kernel{"gtao", "ssao_gtao"};
  static auto images(const GtaoOp& o) {
    return std::tuple(in(o.ray_depth), in(o.normals), in(o.tiles), out(o.ao));
  }
  static std::string defines(const GtaoOp& o) {
    const GtaoParams& p = o.params;
    assert(o.tables.rotations.size() == 2 * static_cast<size_t>(p.slice_count));
    return define("SLICE_COUNT", p.slice_count) + define("STEP_COUNT", p.step_count) +
           defineIf("TILED_RANDOMIZATION", p.tiled) +
           defineIf("ORTHOGRAPHIC", p.screen.ortho != 0) +
           defineIf("UNIT_DEPTH_RANGE", p.hemisphere.depth_range == 1.0f) +
           defineFloats("SLICE_ROTATIONS", o.tables.rotations);
  }
  static LaunchGrid grid(const GtaoOp& o) { return gridOf(o.params.screen); }
  static auto tableArguments(const GtaoOp& o) {
    assert(o.tables.tone.size() == static_cast<size_t>(kGtaoToneSteps) + 1);
    return std::tie(o.tables.tone);
  }
  static PassCost cost(const GtaoOp& o) {  // both sides of each slice
    return {0.0, pixels(o.params.screen) * 2 * o.params.slice_count * o.params.step_count};
  }
};

struct DetailOp {  // multiplies ao in place
  DetailParams params;
  DetailTables tables;
  Image ray_depth, normals, tiles, widths, ao;
};
template <>
struct PassInfo<DetailOp> {
  static constexpr KernelName kernel{"raycast", "ssao_detail"};  // built with DETAIL_PATH
  static auto images(const DetailOp& o) {
    return std::tuple(in(o.ray_depth), in(o.normals), in(o.tiles), optional(o.widths), inOut(o.ao));
  }
  static std::string defines(const DetailOp& o) {
    boundFlag(o.params.rays.thin_width_scale > 0.0f, o.widths, "detail");
    return defineIf("DETAIL_PATH", true) + rayDefines(o.params.rays, o.tables.directions);
  }
  static LaunchGrid grid(const DetailOp& o) { return gridOf(o.params.rays.screen); }
  static std::tuple<> tableArguments(const DetailOp&) { return {}; }
  static PassCost cost(const DetailOp& o) {
    const RaycastParams& r = o.params.rays;
    return {0.0, pixels(r.screen) * r.ray_count * r.step_count};
  }
};

struct BlurOp {
  BlurParams params;
  Image ao_in, ray_depth, normals, tiles, ao_out;
};
template <>
struct PassInfo<BlurOp> {
  static constexpr KernelName kernel{"blur", "ssao_blur"};
  static auto images(const BlurOp& o) {
    return std::tuple(in(o.ao_in), in(o.ray_depth), in(o.normals), in(o.tiles), out(o.ao_out));
  }
  static std::string defines(const BlurOp& o) {
    assert(o.params.taps >= 1 && o.params.taps <= SSAO_MAX_BLUR_TAPS);
    return define("TAPS", o.params.taps) + defineIf("HORIZONTAL", o.params.horizontal);
  }
  static LaunchGrid grid(const BlurOp& o) { return gridOf(o.params.screen); }
  static PassCost cost(const BlurOp& o) { return {4 * pixels(o.params.screen)}; }
};

struct DownsampleOp {
  ResampleParams params;
  Image depth, normals_in, half_depth, half_normals;
};
template <>
struct PassInfo<DownsampleOp> {
  static constexpr KernelName kernel{"resample", "ssao_downsample"};
  static auto images(const DownsampleOp& o) {
    return std::tuple(in(o.depth), optional(o.normals_in), out(o.half_depth), out(o.half_normals));
  }
  static std::string defines(const DownsampleOp& o) {
    return defineIf("HAS_NORMALS", boundFlag(o.params.has_normals, o.normals_in, "downsample")) +
           defineIf("ODD_WIDTH", o.params.full.width % 2);
  }
  static LaunchGrid grid(const DownsampleOp& o) { return halfGrid(o.params); }
  static PassCost cost(const DownsampleOp& o) {  // depth + normals at both sizes
    return {4 * pixels(o.params.full) + 4 * pixels(o.params.half_width, o.params.half_height)};
  }
};

struct UpsampleOp {
  ResampleParams params;
  Image half_ao, half_depth, depth, ao;
};
template <>
struct PassInfo<UpsampleOp> {
  static constexpr KernelName kernel{"resample", "ssao_upsample"};
  static auto images(const UpsampleOp& o) {
    return std::tuple(in(o.half_ao), in(o.half_depth), in(o.depth), out(o.ao));
  }
  static std::string defines(const UpsampleOp& o) {
    return defineIf("ODD_WIDTH", o.params.full.width % 2);
  }
  static LaunchGrid grid(const UpsampleOp& o) { return halfGrid(o.params); }
  static PassCost cost(const UpsampleOp& o) {  // half ao + depth, depth -> ao
    return {2 * pixels(o.params.half_width, o.params.half_height) + 2 * pixels(o.params.full)};
  }
};

// The double-depth passes (r_double_depth_ssao) have no cost model yet.
struct TerrainDownsampleOp {
  ResampleParams params;
  Image terrain, half_terrain;
};
template <>
struct PassInfo<TerrainDownsampleOp> {
  static constexpr KernelName kernel{"terrain", "ssao_terrain_downsample"};
  static auto images(const TerrainDownsampleOp& o) {
    return std::tuple(in(o.terrain), out(o.half_terrain));
  }
  static std::string defines(const TerrainDownsampleOp&) { return {}; }
  static LaunchGrid grid(const TerrainDownsampleOp& o) { return halfGrid(o.params); }
  static PassCost cost(const TerrainDownsampleOp&) { return {}; }
};

struct TerrainBlurOp {
  TerrainBlurParams params;
  Image in, out;
};
template <>
struct PassInfo<TerrainBlurOp> {
  static constexpr KernelName kernel{"terrain", "ssao_terrain_blur"};
  static auto images(const TerrainBlurOp& o) { return std::tuple(in(o.in), out(o.out)); }
  static std::string defines(const TerrainBlurOp& o) { return define("TAPS", o.params.taps); }
  static LaunchGrid grid(const TerrainBlurOp& o) { return gridOf(o.params.screen); }
  static PassCost cost(const TerrainBlurOp&) { return {}; }
};

// Also marks the input normals of terrain pixels the blur moved unusable.
struct CombineTerrainOp {
  CombineTerrainParams params;
  Image depth, terrain, terrain_smooth, combined, normals;
};
template <>
struct PassInfo<CombineTerrainOp> {
  static constexpr KernelName kernel{"terrain", "ssao_combine_terrain"};
  static auto images(const CombineTerrainOp& o) {
    return std::tuple(in(o.depth), in(o.terrain), in(o.terrain_smooth), out(o.combined),
                      optional(o.normals, Access::Update));
  }
  static std::string defines(const CombineTerrainOp& o) {
    boundFlag(o.params.has_normals, o.normals, "combine_terrain");
    return {};
  }
  static LaunchGrid grid(const CombineTerrainOp& o) { return gridOf(o.params.screen); }
  static PassCost cost(const CombineTerrainOp&) { return {}; }
};

struct TerrainAoDownOp {
  TerrainAoParams params;
  Image depth, terrain, ao, half_geometry, half_ao;
};
template <>
struct PassInfo<TerrainAoDownOp> {
  static constexpr KernelName kernel{"terrain_ao", "ssao_terrain_ao_down"};
  static auto images(const TerrainAoDownOp& o) {
    return std::tuple(in(o.depth), in(o.terrain), in(o.ao), out(o.half_geometry), out(o.half_ao));
  }
  static std::string defines(const TerrainAoDownOp&) { return {}; }
  static LaunchGrid grid(const TerrainAoDownOp& o) { return halfGrid(o.params); }
  static PassCost cost(const TerrainAoDownOp&) { return {}; }
};

struct TerrainAoBlurOp {  // the vertical pass writes the change from ao_base
  TerrainAoParams params;
  Image geometry, ao_in, ao_base, out;
};
template <>
struct PassInfo<TerrainAoBlurOp> {
  static constexpr KernelName kernel{"terrain_ao", "ssao_terrain_ao_blur"};
  static auto images(const TerrainAoBlurOp& o) {
    return std::tuple(in(o.geometry), in(o.ao_in), in(o.ao_base), out(o.out));
  }
  static std::string defines(const TerrainAoBlurOp& o) {
    return defineIf("HORIZONTAL", o.params.horizontal);
  }
  static LaunchGrid grid(const TerrainAoBlurOp& o) { return halfGrid(o.params); }
  static PassCost cost(const TerrainAoBlurOp&) { return {}; }
};

struct TerrainAoUpOp {  // ao_out = ao_in + the blur's change
  TerrainAoParams params;
  Image depth, terrain, half_change, ao_in, ao_out;
};
template <>
struct PassInfo<TerrainAoUpOp> {
  static constexpr KernelName kernel{"terrain_ao", "ssao_terrain_ao_up"};
  static auto images(const TerrainAoUpOp& o) {
    return std::tuple(in(o.depth), in(o.terrain), in(o.half_change), in(o.ao_in), out(o.ao_out));
  }
  static std::string defines(const TerrainAoUpOp&) { return {}; }
  static LaunchGrid grid(const TerrainAoUpOp& o) { return gridOf(o.params.full); }
  static PassCost cost(const TerrainAoUpOp&) { return {}; }
};

// Every pass; a backend that cannot run one of them does not build.
using Operation = std::variant<LinearizeDepthOp, NormalsOp, SurfaceTilesOp, OccluderWidthOp,
                               RayDepthOp, PlaneColumnsOp, BlockPlanesOp, OpenBlocksOp, RayTilesOp,
                               RaycastOp, GtaoOp, DetailOp, ShadedTilesOp, BlurTilesOp, BlurOp,
                               DownsampleOp, UpsampleOp, TerrainDownsampleOp, TerrainBlurOp,
                               CombineTerrainOp, TerrainAoDownOp, TerrainAoBlurOp, TerrainAoUpOp>;

struct Pass {
  const char* name;  // its name in timings and reports
  Operation op;
};

// What a pass's reference function takes, in order: its parameters, its tables where it has
// any (an Op's `tables`, built by the planner), then its descriptor's images.
template <typename Op, typename = void>
struct HasTables : std::false_type {};
template <typename Op>
struct HasTables<Op, std::void_t<decltype(&Op::tables)>> : std::true_type {};
template <typename Op>
auto passArguments(const Op& o) {
  if constexpr (HasTables<Op>::value)
    return std::tuple_cat(std::tie(o.params, o.tables), PassInfo<Op>::images(o));
  else
    return std::tuple_cat(std::tie(o.params), PassInfo<Op>::images(o));
}

// The descriptor's images of any pass, and its cost.
template <typename F>
void forEachImage(const Operation& op, F&& f) {
  std::visit(
      [&](const auto& o) {
        using Info = PassInfo<std::decay_t<decltype(o)>>;
        std::apply([&](const auto&... use) { (f(use), ...); }, Info::images(o));
      },
      op);
}
inline PassCost passCost(const Operation& op) {
  return std::visit([](const auto& o) { return PassInfo<std::decay_t<decltype(o)>>::cost(o); }, op);
}

}  // namespace ssao
