// The parameters of every kernel, one struct per kernel, shared verbatim by the OpenCL C
// kernels (each takes its struct as one argument, by value) and the C++ side (the planner
// fills them, the OpenCL backend passes them, the reference reads them). Plain 4-byte scalars
// only, so the layout is the same on the host and on every device.
//
// Fields marked "build option" are compile-time constants in the kernel (loops unroll on them):
// the OpenCL backend builds one program variant per value, the kernel reads the macro, and the
// reference reads the field.
#ifndef SSAO_CL_PARAMS_H
#define SSAO_CL_PARAMS_H

// The screen a pass works on. Pixel (x, y) maps to view space as in screen.h.
typedef struct {
  int width, height;
  float scale_x, scale_y;  // tan(fov/2) per axis (perspective), half extents (orthographic)
  int ortho;
  float sky_depth;  // depths that are not finite, <= 0 or >= this are sky (sky.h)
} ScreenParams;

// depth.cl, ssao_linearize_depth: a projection's hardware depth, 0 at near and 1 at far (or the
// reverse), to planar view depth.
typedef struct {
  ScreenParams screen;  // its ortho field picks the projection
  float near_z, far_z;  // the camera's clip planes, 0 < near_z < far_z
  int reversed;         // 1 at near, 0 at far (reversed Z)
} LinearizeDepthParams;

// normals.cl: view-space normals from the renderer's (rotated by to_view) or from depth.
typedef struct {
  ScreenParams screen;
  int has_input;     // build option HAS_INPUT: use the input normals where they are usable
  float to_view[9];  // row-major rotation of the input normals into view space
} NormalsParams;

// tiles.cl: which tiles of SSAO_TILE_WIDTH x SSAO_TILE_HEIGHT pixels hold a surface (tile
// (tx, ty) covers columns tx * SSAO_TILE_WIDTH onwards, rows ty * SSAO_TILE_HEIGHT onwards). A
// work-group of the ray casting or the horizon search that lies within a tile of sky skips all
// of its work (tiles.h).
#define SSAO_TILE_WIDTH 64
#define SSAO_TILE_HEIGHT 4
typedef struct {
  ScreenParams screen;
  int tiles_x, tiles_y;  // ssao_tile_count of the width and the height
} SurfaceTilesParams;

// blur_tiles.cl, ssao_shaded_tiles: which tiles of a blur pass's input hold an AO below
// 1 - open_tolerance (0 for exactly 1; frame/plan.cpp says why SSM_GTAO takes more).
typedef struct {
  SurfaceTilesParams tiles;
  float open_tolerance;
} ShadedTilesParams;

// blur_tiles.cl, ssao_blur_tiles: the tiles one blur pass works on. reach_x, reach_y: how many
// tiles on either side the pass's taps reach into (along its direction; 0 across it).
typedef struct {
  SurfaceTilesParams tiles;
  int reach_x, reach_y;
} BlurTilesParams;

// The tiles of `tile` pixels that cover `pixels` (the last one may be partly off the screen).
static inline int ssao_tile_count(int pixels, int tile) {
  return (pixels + tile - 1) / tile;
}

// The hemisphere raycast.cl and gtao.cl sample around a pixel at depth d: its radius is
// ssao_hemisphere_radius below, scaled by depth_range along the view axis. SSAOSettings' Radius,
// DepthRange, RadiusExpandStart and RadiusExpandCoef, or their Detail* fields.
typedef struct {
  float radius, depth_range, expand_start, expand_coef;
} HemisphereParams;

// radius * (1 + expand_coef * max(0, d - expand_start)), 1 + 0 for a NaN depth; the kernels and
// the references call this one.
static inline float ssao_hemisphere_radius(HemisphereParams h, float d) {
  const float beyond = d > h.expand_start ? d - h.expand_start : 0.0f;
  return h.radius * (1.0f + h.expand_coef * beyond);
}

// raycast.cl, ssao_raycast: the base ray casting. Also the ray set of the detail path. Its
// direction set and tone table (Brightness, Contrast) come from the host, built by the planner.
typedef struct {
  ScreenParams screen;  // its ortho field is also the build option ORTHOGRAPHIC
  HemisphereParams hemisphere;
  float thickness_scale;  // occluder thickness, in radii (a depth buffer has no back faces)
  float normal_bias;      // ray origin offset along the normal, in radii
  float depth_epsilon;    // relative depth tolerance of the occlusion tests
  unsigned int seed;      // of the per-pixel rotation and step jitter
  int ray_count;          // build option RAY_COUNT
  int step_count;         // build option STEP_COUNT
  int tiled;              // build option TILED_RANDOMIZATION (r_optimized_ssao)
  // > 0 (build option THIN_OCCLUDERS): a ray is blocked only if its step least far behind the
  // visible surface lies less than this times the visible object's width behind it (widths.cl)
  float thin_width_scale;
  // Near steps (build option NEAR_STEP_COUNT): per ray, near_step_count more steps within
  // near_reach radii, the occluder thickness scaled alike (raycast.cl)
  int near_step_count;
  float near_reach;
} RaycastParams;

// block_planes.cl and open_blocks.cl: the blocks of SSAO_PLANE_BLOCK x SSAO_PLANE_BLOCK pixels
// whose every ray is open (nothing within any pixel's reach lies above its tangent plane), which
// the ray casting gives its open AO without sampling. Block (bx, by) covers columns
// bx * SSAO_PLANE_BLOCK onwards, rows by * SSAO_PLANE_BLOCK onwards.
#define SSAO_PLANE_BLOCK 32
// A block's summary (BlockPlanesParams), as planes of `blocks` floats each, and the same per
// column of a block (the first pass; planes of width * blocks_y floats). With ray_depth's column
// and row (jx, jy) of pixel j and g(j) = 1 / depth(j), the plane function of a pixel i is
// P_i(j) = (jx ax + jy ay + a0 - nz) / dot(p_i, n_i) (raycast.cl's ax, ay, a0): g(j) = P_i(j) on
// its tangent plane. The block's reference plane P is that of its centre pixel (0 if the centre
// is sky or faces away).
enum {
  SSAO_PLANE_E,      // max over the surface pixels j of g(j) - P(j) (-inf: no surface)
  SSAO_PLANE_D_MIN,  // the surface depths' range (+inf, -inf: no surface)
  SSAO_PLANE_D_MAX,
  SSAO_PLANE_LO_X,  // the range of P_i - P's coefficients (x, y, constant) over the pixels i
  SSAO_PLANE_LO_Y,
  SSAO_PLANE_LO_0,
  SSAO_PLANE_HI_X,
  SSAO_PLANE_HI_Y,
  SSAO_PLANE_HI_0,
  SSAO_PLANE_T_MIN,  // the range of depth(i) / -dot(p_i, n_i) (+inf where dot >= 0 or NaN)
  SSAO_PLANE_T_MAX,
  SSAO_PLANE_X_MIN,  // the view-space x and y ranges of the surface points
  SSAO_PLANE_X_MAX,
  SSAO_PLANE_Y_MIN,
  SSAO_PLANE_Y_MAX,
  SSAO_PLANE_COLUMN_CHANNELS,  // the first pass's channels; the block's add P's coefficients
  SSAO_PLANE_P_X = SSAO_PLANE_COLUMN_CHANNELS,
  SSAO_PLANE_P_Y,
  SSAO_PLANE_P_0,
  SSAO_PLANE_CHANNELS
};
// Whether a channel of the first pass is a maximum over the block's pixels (else a minimum).
static inline int ssao_plane_channel_is_max(int c) {
  return c == SSAO_PLANE_E || c == SSAO_PLANE_D_MAX || c == SSAO_PLANE_HI_X ||
         c == SSAO_PLANE_HI_Y || c == SSAO_PLANE_HI_0 || c == SSAO_PLANE_T_MAX ||
         c == SSAO_PLANE_X_MAX || c == SSAO_PLANE_Y_MAX;
}
typedef struct {
  ScreenParams screen;
  int blocks_x, blocks_y;  // ssao_tile_count of the width and the height, SSAO_PLANE_BLOCK
} BlockPlanesParams;
// open_blocks.cl: the ray casting's parameters, and the blocks.
typedef struct {
  RaycastParams rays;
  int blocks_x, blocks_y;
} OpenBlocksParams;

// ray_depth.cl: the depth the ray casting, the horizon search and the blur read (raycast.cl,
// gtao.cl, blur.cl), with a border of one pixel all around: pixel (x, y) of the screen lies at
// SSAO_RAY_DEPTH_INDEX(x, y, width), x and y from -1 (the border) to width (height). It holds
// the depth of a surface as it is and +infinity for sky and on the border. A step off the
// image reads the border, and no step blocks (no tap weighs) at a depth of +infinity, so the
// kernels test neither the screen's bounds nor the sky there.
#define SSAO_RAY_DEPTH_STRIDE(width) ((width) + 2)
#define SSAO_RAY_DEPTH_INDEX(x, y, width) (((y) + 1) * SSAO_RAY_DEPTH_STRIDE(width) + (x) + 1)
#define SSAO_RAY_DEPTH_COUNT(width, height) \
  ((size_t)SSAO_RAY_DEPTH_STRIDE(width) * (size_t)((height) + 2))
typedef struct {
  ScreenParams screen;
} RayDepthParams;

// widths.cl: the width of the object each pixel shows, from the runs of continuous depth through
// it along its row and its column: up to SSAO_WIDTH_RUN pixels each way, a neighbour continuing
// the run while its depth is within SSAO_WIDTH_CONTINUITY (relative) of the one before. A run
// that reaches SSAO_WIDTH_RUN on either side is open: the object counts as wide.
#define SSAO_WIDTH_RUN 8
#define SSAO_WIDTH_CONTINUITY 0.03f
typedef struct {
  ScreenParams screen;
} OccluderWidthParams;

// raycast.cl built with DETAIL_PATH, ssao_detail: the detail path of SSM_HQ, mixed into the AO.
typedef struct {
  RaycastParams rays;  // with the Detail* settings
  float strength;      // DetailStrength
  float fade_out;      // DetailFadeOut
} DetailParams;

// gtao.cl: horizon-based ambient occlusion (r_ssao_method = SSM_GTAO), beyond the specification.
// Its slice rotations and tone table (Brightness, Contrast) come from the host, built by the
// planner.
typedef struct {
  ScreenParams screen;  // its ortho field is also the build option ORTHOGRAPHIC
  HemisphereParams hemisphere;
  float falloff;        // the horizon falls off over the outer `falloff` fraction of the radius
  float thin_occluder;  // 0..1: how fast the horizon sinks back towards lower samples
  float depth_epsilon;  // relative: a sample must be this far above the tangent plane to count
  unsigned int seed;    // of the per-pixel slice rotation and step jitter
  int slice_count;      // build option SLICE_COUNT
  int step_count;       // build option STEP_COUNT: steps on each side of a slice
  int tiled;            // build option TILED_RANDOMIZATION (r_optimized_ssao)
} GtaoParams;

// blur.cl: one 1-D pass of the depth-aware blur.
#define SSAO_MAX_BLUR_TAPS 16
typedef struct {
  ScreenParams screen;
  int horizontal;                     // build option HORIZONTAL: 1 along rows, 0 along columns
  float strength, depth_sensitivity;  // BlurStrength, BlurDepthSensitivity
  float normal_tolerance;             // a change of the normal a tap takes at full weight
  int taps;                           // build option TAPS: BlurTapCount
  // Spatial weight of tap |i|, i <= taps: a Gaussian with sigma = taps / 2 pixels. A field, not
  // a table in memory: a load from a buffer cannot leave PoCL's work-item loop (the store may
  // alias it), and a uniform load in the loop becomes a gather per tap.
  float spatial[SSAO_MAX_BLUR_TAPS + 1];
} BlurParams;

// resample.cl, ssao_downsample and ssao_upsample (r_half_scale_ssao).
typedef struct {
  ScreenParams full;  // the full-resolution screen
  int half_width, half_height;
  int has_normals;  // downsample, build option HAS_NORMALS: carry the input normals too
  float tolerance;  // upsample: relative depth within which half-resolution samples blend
} ResampleParams;

// terrain.cl, ssao_terrain_blur: one 1-D pass of the double-depth terrain blur (at half
// resolution; ssao_terrain_downsample takes ResampleParams).
typedef struct {
  ScreenParams screen;
  int horizontal;
  float span;        // world units the taps reach each side, measured along the surface
  float continuity;  // a tap farther from the centre than this times its span lies elsewhere
  int taps;          // build option TAPS
} TerrainBlurParams;

// terrain_ao.cl: the double-depth AO blur along the terrain, its half-resolution images and its
// passes (ssao_terrain_ao_blur at half_width x half_height).
typedef struct {
  ScreenParams full;  // the full-resolution screen
  int half_width, half_height;
  int horizontal;      // ssao_terrain_ao_blur, build option HORIZONTAL
  float radius;        // world units along the terrain the AO is averaged over
  float object_scale;  // an object at distance e from the pixel shortens the radius to this * e
  float epsilon;       // as CombineTerrainParams: what is this far in front of the terrain
} TerrainAoParams;

// terrain.cl, ssao_combine_terrain: the scene laid over the smoothed terrain (given at
// half_width x half_height).
typedef struct {
  ScreenParams screen;
  int half_width, half_height;
  float epsilon;    // relative: an object this far in front of the terrain keeps its depth
  int has_normals;  // mark the input normals of terrain pixels unusable
} CombineTerrainParams;

#endif
