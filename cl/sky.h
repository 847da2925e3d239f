// What is sky, shared verbatim by the kernels, the C++ reference and the library's users
// (ssao::isSky): a depth that is not finite, <= 0, or >= the sky threshold. Comparisons only
// (no isfinite), so it survives any math flags: NaN fails both.
#ifndef SSAO_CL_SKY_H
#define SSAO_CL_SKY_H

static inline int ssao_is_surface(float d, float sky_depth) {
  return d > 0.0f && d < sky_depth;
}

#endif
