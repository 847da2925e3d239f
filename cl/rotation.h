// Per-pixel rotation of the ray directions, shared verbatim by the kernels and the C++
// reference. cos/sin of an angle from the hash, by polynomials: OpenCL's cos()/sin() are
// calls that stop PoCL vectorising the work-item loop, and a table lookup is a gather.
#ifndef SSAO_CL_ROTATION_H
#define SSAO_CL_ROTATION_H

// Angle = (quadrant + f) * pi/2 with f in [0, 1) from 22 bits and the quadrant from 2 bits of h.
// On [0, pi/2] Taylor series to degree 10 and 11 are within 3e-6 of cos and sin; the quadrant
// is applied exactly by swapping and negating.
static inline float ssao_quarter_cos(float a) {
  const float a2 = a * a;
  return 1.0f +
         a2 * (-0.5f + a2 * (1.0f / 24 +
                             a2 * (-1.0f / 720 + a2 * (1.0f / 40320 + a2 * (-1.0f / 3628800)))));
}

static inline float ssao_quarter_sin(float a) {
  const float a2 = a * a;
  return a * (1.0f +
              a2 * (-1.0f / 6 +
                    a2 * (1.0f / 120 +
                          a2 * (-1.0f / 5040 + a2 * (1.0f / 362880 + a2 * (-1.0f / 39916800))))));
}

static inline float ssao_rotation_angle_in_quadrant(unsigned int h) {
  return (float)(h >> 10) * (1.57079632679f / 4194304.0f);
}

// The quadrant q = 0..3 rotates (c, s) by q * 90 degrees: odd q swaps to (-s, c), q >= 2
// negates. Blended arithmetically: nested selects on q compile to a switch, which stops PoCL
// vectorising the work-item loop.
static inline float ssao_quadrant_odd(unsigned int h) {
  return (float)((h >> 8) & 1u);
}
static inline float ssao_quadrant_sign(unsigned int h) {
  return 1.0f - 2.0f * (float)((h >> 9) & 1u);
}

static inline float ssao_rotation_cos(unsigned int h) {
  const float a = ssao_rotation_angle_in_quadrant(h), odd = ssao_quadrant_odd(h);
  const float c = ssao_quarter_cos(a), s = ssao_quarter_sin(a);
  return ssao_quadrant_sign(h) * (c + odd * (-s - c));
}

static inline float ssao_rotation_sin(unsigned int h) {
  const float a = ssao_rotation_angle_in_quadrant(h), odd = ssao_quadrant_odd(h);
  const float c = ssao_quarter_cos(a), s = ssao_quarter_sin(a);
  return ssao_quadrant_sign(h) * (s + odd * (c - s));
}

// r_optimized_ssao: the rotation and the step jitter come from a 4x4 tile instead of a
// per-pixel hash. The pixel's rank k in the tile is the 4x4 Bayer order (neighbours differ as
// much as possible), its rotation (k + 0.5) / 16 of a turn, expressed as the h that
// ssao_rotation_cos/sin decode: quadrant k / 4 in bits 8-9, the fraction of the quadrant in the
// top bits. The seed turns the whole pattern.
static inline unsigned int ssao_bayer4(unsigned int x, unsigned int y) {
  const unsigned int a = x ^ y;
  return ((a & 1u) << 3) | ((y & 1u) << 2) | (a & 2u) | ((y & 2u) >> 1);
}

static inline unsigned int ssao_tile_rank(unsigned int x, unsigned int y, unsigned int seed) {
  return (ssao_bayer4(x & 3u, y & 3u) + seed) & 15u;
}

static inline unsigned int ssao_tile_rotation_hash(unsigned int k) {
  return ((k >> 2) << 8) | ((2u * (k & 3u) + 1u) << 29);
}

// A second permutation of the rank, so the jitter is not in step with the rotation.
static inline float ssao_tile_jitter(unsigned int k) {
  return ((float)((k * 7u + 3u) & 15u) + 0.5f) * (1.0f / 16.0f);
}

// The pixel's rotation (an h for ssao_rotation_cos/sin) and its step jitter in (0, 1): from the
// 4x4 tile when `tiled` (r_optimized_ssao), else from the pixel hash. Kernels pass SSAO_TILED,
// a constant, so only one side is compiled.
static inline unsigned int ssao_noise_rotation(unsigned int x, unsigned int y, unsigned int seed,
                                               int tiled) {
  return tiled ? ssao_tile_rotation_hash(ssao_tile_rank(x, y, seed)) : ssao_pixel_hash(x, y, seed);
}

static inline float ssao_noise_jitter(unsigned int x, unsigned int y, unsigned int seed, int tiled,
                                      unsigned int rotation) {
  return tiled ? ssao_tile_jitter(ssao_tile_rank(x, y, seed))
               : ((float)(ssao_hash(rotation) >> 8) + 0.5f) * (1.0f / 16777216.0f);
}

#ifdef TILED_RANDOMIZATION
#define SSAO_TILED 1
#else
#define SSAO_TILED 0
#endif

#endif
