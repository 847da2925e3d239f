// What is sky, shared verbatim by the kernels, the C++ reference and the library's users
// (ssao::isSky): a depth that is not finite, <= 0, or >= the sky threshold; and what is terrain.
// Comparisons only (no isfinite), so it survives any math flags: NaN fails both.
#ifndef SSAO_CL_SKY_H
#define SSAO_CL_SKY_H

static inline int ssao_is_surface(float d, float sky_depth) {
  return d > 0.0f && d < sky_depth;
}

// Double depth: whether a pixel of scene depth d shows the terrain of depth t, that is, no
// object stands in front of it by more than epsilon (relative).
static inline int ssao_on_terrain(float d, float t, float sky_depth, float epsilon) {
  return ssao_is_surface(t, sky_depth) && !(d < t * (1.0f - epsilon));
}

#endif
