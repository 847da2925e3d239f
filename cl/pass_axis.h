// The view-space axes of a 1-D pass along a row (horizontal) or a column, for double depth's
// blurs along the terrain (terrain.cl, terrain_ao.cl); shared verbatim with their C++
// reference. Under the conventions of screen.h, the view-space position of pixel coordinate t
// along the pass at depth d is, along the pass and across it,
//   ((along_a * t + along_b) * m, across * m),  m = ortho ? 1 : d,
// where `across` belongs to the row (column) of pixel (x, y).
#ifndef SSAO_CL_PASS_AXIS_H
#define SSAO_CL_PASS_AXIS_H

typedef struct {
  float along_a, along_b, across;
} PassAxis;

static inline PassAxis ssao_pass_axis(int horizontal, int x, int y, int width, int height,
                                      float scale_x, float scale_y) {
  PassAxis a;
  a.along_a = horizontal ? 2.0f * scale_x / width : -2.0f * scale_y / height;
  a.along_b = horizontal ? scale_x * (1.0f / width - 1.0f) : scale_y * (1.0f - 1.0f / height);
  a.across = horizontal ? scale_y * (1.0f - 2.0f * (y + 0.5f) / height)
                        : scale_x * (2.0f * (x + 0.5f) / width - 1.0f);
  return a;
}

#endif
