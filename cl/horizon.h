// The arithmetic of horizon-based AO (gtao.cl), shared verbatim by the kernel and the C++
// reference. No transcendental builtins: PoCL does not vectorise the work-item loop over them.
#ifndef SSAO_CL_HORIZON_H
#define SSAO_CL_HORIZON_H

// acos(x) for x in [-1, 1] (Abramowitz and Stegun 4.4.45: |error| <= 6.8e-5 rad), with the
// reflection acos(-x) = pi - acos(x) applied by one select.
static inline float ssao_acos(float x) {
  const float a = x < 0.0f ? -x : x;
  const float r =
      sqrt(1.0f - a) * (1.5707288f + a * (-0.2121144f + a * (0.0742610f - 0.0187293f * a)));
  return x < 0.0f ? 3.14159265f - r : r;
}

// The cosine-weighted visible arc of one side of a slice, from the view vector to horizon
// angle h (signed, in the slice plane), for the projected normal at angle n:
//   integral of cos(t - n) |sin t| dt / 2 = (cos n + 2 h sin n - cos(2 h - n)) / 4
// with cos h and sin h given, so that cos(2h - n) needs no cos().
static inline float ssao_horizon_arc(float h, float cos_h, float sin_h, float cos_n, float sin_n) {
  const float cos_2h = 2.0f * cos_h * cos_h - 1.0f, sin_2h = 2.0f * sin_h * cos_h;
  return 0.25f * (cos_n + 2.0f * h * sin_n - (cos_2h * cos_n + sin_2h * sin_n));
}

#endif
