// Integer hash shared verbatim by the kernels and the C++ reference, so both draw the same
// per-pixel random rotation and step jitter. Pure 32-bit integer arithmetic: bit-exact on
// every OpenCL device and in C++.
#ifndef SSAO_CL_HASH_H
#define SSAO_CL_HASH_H

// "lowbias32" (Chris Wellons' hash prospector): good avalanche for consecutive inputs.
static inline unsigned int ssao_hash(unsigned int x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

static inline unsigned int ssao_pixel_hash(unsigned int x, unsigned int y, unsigned int seed) {
  return ssao_hash(x * 0x8da6b343U ^ ssao_hash(y * 0xd8163841U ^ seed));
}

#endif
