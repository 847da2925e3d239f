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

static inline float ssao_rotation_cos(unsigned int h) {
  const float a = ssao_rotation_angle_in_quadrant(h);
  const unsigned int q = (h >> 8) & 3u;
  const float c = ssao_quarter_cos(a), s = ssao_quarter_sin(a);
  return q == 0u ? c : (q == 1u ? -s : (q == 2u ? -c : s));
}

static inline float ssao_rotation_sin(unsigned int h) {
  const float a = ssao_rotation_angle_in_quadrant(h);
  const unsigned int q = (h >> 8) & 3u;
  const float c = ssao_quarter_cos(a), s = ssao_quarter_sin(a);
  return q == 0u ? s : (q == 1u ? c : (q == 2u ? -s : -c));
}

#endif
